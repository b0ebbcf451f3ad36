#include "magic_trick_kernel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>
#include <ceres/problem.h>
#include <glog/logging.h>

#include "compressed_block_cost.h"
#include "grid_cells.h"
#include "parallel.h"
#include "tirefit/magic_trick.h"

namespace tirefit {
namespace {

using Eigen::ArrayXd;

// The data as columns: |x|, ln|x| (0 where x = 0), a mask that is 0 where
// x = 0, the weight w and the measurement y.
struct Columns {
  ArrayXd abs_x;
  ArrayXd log_abs_x;
  ArrayXd nonzero;
  ArrayXd w;
  ArrayXd y;
};

std::shared_ptr<const Columns> MakeColumns(const FitData& data, bool load_scaled) {
  auto columns = std::make_shared<Columns>();
  const int64_t n = data.num_rows();
  columns->abs_x.resize(n);
  columns->log_abs_x.resize(n);
  columns->nonzero.resize(n);
  columns->w.resize(n);
  columns->y = Eigen::Map<const ArrayXd>(data.y.data(), n);
  for (int64_t r = 0; r < n; ++r) {
    const double* in = data.row_inputs(r);
    const double x = in[0];
    columns->abs_x[r] = std::abs(x);
    columns->nonzero[r] = x != 0.0 ? 1.0 : 0.0;
    columns->log_abs_x[r] = x != 0.0 ? std::log(std::abs(x)) : 0.0;
    columns->w[r] = load_scaled ? x * in[MagicTrick::kLoad] : x;
  }
  return columns;
}

// |A|^P, with 0^P = 0 as AbsPow has it.
double AbsPowOf(double a, double p) { return a == 0.0 ? 0.0 : std::pow(std::abs(a), p); }

// Residuals and analytic Jacobian of rows [begin, begin + n).
class BlockCost final : public ceres::CostFunction {
 public:
  BlockCost(std::shared_ptr<const Columns> columns, int64_t begin, int n)
      : columns_(std::move(columns)), begin_(begin) {
    set_num_residuals(n);
    mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double a = parameters[0][MagicTrick::kA];
    const double b = parameters[0][MagicTrick::kB];
    const double p = parameters[0][MagicTrick::kP];
    const int n = num_residuals();
    // ln|A·x| straight from the product: ln|A| + ln|x| would lose the digits
    // of ∂r/∂P where |A·x| ≈ 1.
    const ArrayXd u = std::abs(a) * columns_->abs_x.segment(begin_, n);
    const ArrayXd log_u = (u > 0.0).select(u.log(), 0.0);
    const ArrayXd t = (u > 0.0).select((p * log_u).exp(), 0.0);
    const ArrayXd inverse_d = 1.0 / (1.0 + t);
    const ArrayXd g = columns_->w.segment(begin_, n) * inverse_d;
    Eigen::Map<ArrayXd>(residuals, n) = columns_->y.segment(begin_, n) - b * g;
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> jacobian(jacobians[0], n,
                                                                                  3);
    const ArrayXd bgt_over_d = b * g * t * inverse_d;
    jacobian.col(MagicTrick::kA) = (a == 0.0 ? 0.0 : p / a) * bgt_over_d.matrix();
    jacobian.col(MagicTrick::kB) = -g.matrix();
    jacobian.col(MagicTrick::kP) = (bgt_over_d * log_u).matrix();
    return true;
  }

 private:
  std::shared_ptr<const Columns> columns_;
  int64_t begin_;
};

// Rows per chunk in the grid's passes: the chunk's columns stay in L1/L2.
constexpr int64_t kGridChunk = 2048;
// The (A, P) table is (Syg, Sgg) per pair per thread; beyond this many pairs
// the generic search serves.
constexpr int64_t kMaxGridPairs = 1 << 20;

// The values each of A, B, P takes in the grid (a fixed one takes one).
struct GridValues {
  std::vector<double> values[3];
  int axis_of[3] = {-1, -1, -1};  // axis index per parameter, -1 if fixed
};

GridValues ValuesOf(const GridSearchOptions& options) {
  GridValues grid;
  CHECK_EQ(options.fixed_values.size(), 3u);
  for (int k = 0; k < 3; ++k) grid.values[k] = {options.fixed_values[k]};
  for (size_t axis = 0; axis < options.axes.size(); ++axis) {
    const int parameter = options.axes[axis].parameter;
    grid.values[parameter] = options.axes[axis].range.Values();
    grid.axis_of[parameter] = static_cast<int>(axis);
  }
  return grid;
}

// Adds Σ y·g and Σ g² over rows [begin, end) for every (A, P) pair into
// `sums` (pair a·nP + p at 2·pair, 2·pair + 1).
void AccumulatePairs(const Columns& columns, const GridValues& grid, int64_t begin, int64_t end,
                     std::vector<double>* sums) {
  const std::vector<double>& a_values = grid.values[MagicTrick::kA];
  const std::vector<double>& p_values = grid.values[MagicTrick::kP];
  const size_t n_p = p_values.size();
  ArrayXd abs_x_pow(kGridChunk);
  for (int64_t chunk = begin; chunk < end; chunk += kGridChunk) {
    const int64_t n = std::min(kGridChunk, end - chunk);
    const auto w = columns.w.segment(chunk, n);
    const auto y = columns.y.segment(chunk, n);
    for (size_t ip = 0; ip < n_p; ++ip) {
      const double p = p_values[ip];
      abs_x_pow.head(n) =
          columns.nonzero.segment(chunk, n) * (p * columns.log_abs_x.segment(chunk, n)).exp();
      for (size_t ia = 0; ia < a_values.size(); ++ia) {
        const double a_pow = AbsPowOf(a_values[ia], p);
        const auto g = w / (1.0 + a_pow * abs_x_pow.head(n));
        double* pair = sums->data() + 2 * (ia * n_p + ip);
        pair[0] += (y * g).sum();
        pair[1] += g.square().sum();
      }
    }
  }
}

// A running best over cells in loop order, with the improvements it made.
struct Scan {
  double best = std::numeric_limits<double>::infinity();
  int64_t non_finite = 0;
  std::vector<std::pair<double, int64_t>> improvements;  // (χ², cell)
};

// χ² of cells [first, last) from the pair table, in loop order.
void ScanCells(const GridSearchOptions& options, const GridValues& grid,
               const std::vector<double>& sums, double syy, int64_t first, int64_t last,
               Scan* scan) {
  const size_t n_axes = options.axes.size();
  std::vector<int64_t> size(n_axes), index(n_axes);
  std::vector<int> parameter(n_axes);
  for (size_t axis = 0; axis < n_axes; ++axis) {
    parameter[axis] = options.axes[axis].parameter;
    size[axis] = static_cast<int64_t>(grid.values[parameter[axis]].size());
  }
  int64_t rest = first;
  for (size_t axis = n_axes; axis-- > 0;) {
    index[axis] = rest % size[axis];
    rest /= size[axis];
  }
  int64_t at[3] = {0, 0, 0};  // index per parameter
  for (size_t axis = 0; axis < n_axes; ++axis) at[parameter[axis]] = index[axis];
  const int64_t n_p = static_cast<int64_t>(grid.values[MagicTrick::kP].size());
  const std::vector<double>& b_values = grid.values[MagicTrick::kB];
  for (int64_t cell = first; cell < last; ++cell) {
    const double* pair = sums.data() + 2 * (at[MagicTrick::kA] * n_p + at[MagicTrick::kP]);
    const double b = b_values[static_cast<size_t>(at[MagicTrick::kB])];
    const double chi2 = syy - 2.0 * b * pair[0] + b * b * pair[1];
    if (!std::isfinite(chi2)) {
      ++scan->non_finite;
    } else if (chi2 < scan->best) {
      scan->best = chi2;
      scan->improvements.emplace_back(chi2, cell);
    }
    for (size_t axis = n_axes; axis-- > 0;) {  // odometer, last axis fastest
      if (++index[axis] < size[axis]) {
        at[parameter[axis]] = index[axis];
        break;
      }
      index[axis] = 0;
      at[parameter[axis]] = 0;
    }
  }
}

}  // namespace

void MagicTrickKernel::AddResiduals(const FitData& data, const ResidualOptions& options,
                                    double* params, ceres::Problem* problem) const {
  CHECK_GT(options.rows_per_block, 0);
  const std::shared_ptr<const Columns> columns = MakeColumns(data, load_scaled_);
  for (int64_t begin = 0; begin < data.num_rows(); begin += options.rows_per_block) {
    const int n =
        static_cast<int>(std::min<int64_t>(options.rows_per_block, data.num_rows() - begin));
    AddBlock(new BlockCost(columns, begin, n), options.compress_blocks, params, problem);
  }
}

bool MagicTrickKernel::SearchGrid(const FitData& data, const GridSearchOptions& options,
                                  int num_threads, GridSearchSummary* summary) const {
  const GridValues grid = ValuesOf(options);
  const int64_t pairs = static_cast<int64_t>(grid.values[MagicTrick::kA].size() *
                                             grid.values[MagicTrick::kP].size());
  if (pairs > kMaxGridPairs) return false;
  const std::shared_ptr<const Columns> columns = MakeColumns(data, load_scaled_);
  const double syy = columns->y.square().sum();

  // Row-parallel pass: each thread sums its rows for every pair.
  const int64_t n_rows = data.num_rows();
  // Threads need a few dozen rows each to be worth starting.
  const int row_threads =
      static_cast<int>(std::min<int64_t>(num_threads, std::max<int64_t>(1, n_rows / 64)));
  std::vector<std::vector<double>> partial(static_cast<size_t>(row_threads),
                                           std::vector<double>(static_cast<size_t>(2 * pairs)));
  ParallelFor(row_threads, n_rows, [&](int t, int64_t begin, int64_t end) {
    AccumulatePairs(*columns, grid, begin, end, &partial[static_cast<size_t>(t)]);
  });
  for (size_t t = 1; t < partial.size(); ++t) {
    for (size_t i = 0; i < partial[0].size(); ++i) partial[0][i] += partial[t][i];
  }

  // Cell-parallel scan; each thread's improvements are filtered against the
  // running best of the cells before its range, which keeps exactly the
  // improvements of a single sequential scan.
  int64_t cells = 1;
  for (const GridAxis& axis : options.axes) cells *= axis.range.size();
  std::vector<Scan> scans(static_cast<size_t>(std::min<int64_t>(num_threads, cells)));
  ParallelFor(static_cast<int>(scans.size()), cells, [&](int t, int64_t begin, int64_t end) {
    ScanCells(options, grid, partial[0], syy, begin, end, &scans[static_cast<size_t>(t)]);
  });
  const GridCells decode(options, {grid.values[0][0], grid.values[1][0], grid.values[2][0]});
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> params;
  for (const Scan& scan : scans) {
    summary->non_finite_cells += scan.non_finite;
    for (const auto& [chi2, cell] : scan.improvements) {
      if (chi2 >= best) continue;
      best = chi2;
      decode.Decode(cell, &params);
      summary->trace.push_back({chi2, params});
    }
  }
  if (!summary->trace.empty()) {
    summary->parameters = summary->trace.back().parameters;
    summary->chi2 = best;
  }
  return true;
}

}  // namespace tirefit
