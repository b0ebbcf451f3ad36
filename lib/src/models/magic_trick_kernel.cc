#include "models/magic_trick_kernel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>
#include <ceres/problem.h>
#include <glog/logging.h>

#include "solve/compressed_block_cost.h"
#include "solve/grid_cells.h"
#include "solve/grid_progress.h"
#include "models/magic_trick_simd.h"
#include "util/parallel.h"
#include "tirefit/models/magic_trick.h"

namespace tirefit {
namespace {

// A block of rows as columns: |x|, ln|x| (0 where x = 0), a mask that is 0
// where x = 0, the factor w of B and the measurement y. A row's factor c (the
// channel scale times √ of the row's weight) is folded into w and y: the
// residual c·(y − B·w/(1 + |A·x|^P)) and its Jacobian are those of the
// columns c·y and c·w, so the kernel's loops serve weighted rows unchanged.
struct Columns {
  std::vector<double> abs_x;
  std::vector<double> log_abs_x;
  std::vector<double> nonzero;
  std::vector<double> w;
  const double* y = nullptr;  // the data's own when no factor applies, else scaled_y
  std::vector<double> scaled_y;  // c·y
};

// The kernel serves objectives of one channel (at any scale and row
// weights, folded into the columns) and rows that the SIMD loops can count
// in int (the generic path takes more).
bool Serves(const Objective& objective) {
  return objective.channels().size() == 1 &&
         objective.inputs().num_rows() <= std::numeric_limits<int>::max();
}

// Where the rows come from: the objective's prepared inputs and its one
// channel, each row's w and y multiplied by scale·sqrt_weights[r] (by scale
// alone when `sqrt_weights` is null; the defaults give the unweighted,
// unscaled residuals). The columns are built a block or chunk at a time
// into buffers their caller reuses, never for all rows at once: fresh
// memory costs a page fault per 4 KiB on first touch, which on some VMs
// costs more than the arithmetic, and a block's columns stay in cache.
struct ColumnSource {
  const Objective* objective = nullptr;
  bool load_scaled = true;
  const std::vector<double>* sqrt_weights = nullptr;
  double scale = 1.0;

  // The columns of rows [begin, end) into `columns` (index 0 is row
  // `begin`); `with_logs`: also ln|x| and the mask, which only the grid
  // needs.
  void Fill(int64_t begin, int64_t end, bool with_logs, Columns* columns) const {
    const PreparedInputs& inputs = objective->inputs();
    const size_t n = static_cast<size_t>(end - begin);
    columns->abs_x.resize(n);
    columns->w.resize(n);
    const double* y =
        objective->data().channels[static_cast<size_t>(objective->channels()[0])].data() + begin;
    columns->y = y;
    const double* rows = inputs.row(begin);
    const size_t stride = static_cast<size_t>(inputs.stride);
    double* abs_x = columns->abs_x.data();
    double* w = columns->w.data();
    for (size_t r = 0; r < n; ++r) {
      const double x = rows[r * stride + MagicTrick::kSlip];
      abs_x[r] = std::abs(x);
      w[r] = load_scaled ? x * rows[r * stride + MagicTrick::kLoad] : x;
    }
    if (sqrt_weights != nullptr || scale != 1.0) {  // c·w and c·y (c = 1 changes no bit)
      columns->scaled_y.resize(n);
      double* scaled_y = columns->scaled_y.data();
      for (size_t r = 0; r < n; ++r) {
        const double factor =
            sqrt_weights == nullptr ? scale : scale * (*sqrt_weights)[static_cast<size_t>(begin) + r];
        w[r] *= factor;
        scaled_y[r] = y[r] * factor;
      }
      columns->y = scaled_y;
    }
    if (!with_logs) return;
    columns->log_abs_x.resize(n);
    columns->nonzero.resize(n);
    LogAbsColumn(columns->abs_x.data(), static_cast<int>(n), columns->log_abs_x.data(),
                 columns->nonzero.data());
  }
};

// The calling thread's columns for one block, reused from call to call
// (Ceres evaluates blocks on its own threads).
Columns* ThreadColumns() {
  thread_local Columns columns;
  return &columns;
}

// |A|^P, with 0^P = 0 as AbsPow has it.
double AbsPowOf(double a, double p) { return a == 0.0 ? 0.0 : std::pow(std::abs(a), p); }

// What a block needs of the parameters: the fixed values of (A, B, P) and
// which of them the block's parameter vector holds.
struct BlockParameters {
  std::array<double, 3> values;
  std::vector<int> free;

  // (A, B, P) with the free ones from the block's parameter vector.
  std::array<double, 3> With(const double* free_values) const {
    std::array<double, 3> all = values;
    for (size_t j = 0; j < free.size(); ++j) all[static_cast<size_t>(free[j])] = free_values[j];
    return all;
  }
};

// Rows [begin, begin + n) as n residuals with their analytic Jacobian.
class BlockCost final : public ceres::CostFunction {
 public:
  BlockCost(const ColumnSource& source, std::shared_ptr<const std::vector<double>> sqrt_weights,
            BlockParameters parameters, int64_t begin, int n)
      : source_(source), sqrt_weights_(std::move(sqrt_weights)),
        parameters_(std::move(parameters)), begin_(begin) {
    set_num_residuals(n);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(parameters_.free.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::array<double, 3> p = parameters_.With(parameters[0]);
    const int n = num_residuals();
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
    // With (A, B, P) all free the kernel writes Ceres' Jacobian itself;
    // otherwise its free columns are copied out of the full one.
    const bool all_free = parameters_.free.size() == 3;
    std::vector<double> full;
    if (jacobian != nullptr && !all_free) full.resize(static_cast<size_t>(n) * 3);
    Columns* columns = ThreadColumns();
    source_.Fill(begin_, begin_ + n, false, columns);
    MagicTrickResiduals(columns->abs_x.data(), columns->w.data(), columns->y, n,
                        p[MagicTrick::kA], p[MagicTrick::kB], p[MagicTrick::kP], residuals,
                        jacobian == nullptr ? nullptr : all_free ? jacobian : full.data());
    if (jacobian == nullptr || all_free) return true;
    const size_t k = parameters_.free.size();
    for (size_t r = 0; r < static_cast<size_t>(n); ++r) {
      for (size_t j = 0; j < k; ++j) {
        jacobian[r * k + j] = full[r * 3 + static_cast<size_t>(parameters_.free[j])];
      }
    }
    return true;
  }

 private:
  ColumnSource source_;
  std::shared_ptr<const std::vector<double>> sqrt_weights_;  // what source_ points at
  BlockParameters parameters_;
  int64_t begin_;
};

// The sums of two sets of rows.
NormalEquations Add(const NormalEquations& a, const NormalEquations& b) {
  NormalEquations sum = a;
  for (int i = 0; i < 6; ++i) {
    sum.jtj[i] += b.jtj[i];
    sum.second_order[i] += b.second_order[i];
  }
  for (int i = 0; i < 3; ++i) sum.jtr[i] += b.jtr[i];
  sum.rtr += b.rtr;
  return sum;
}

// All rows compressed to k + 1 residuals (see compressed_block_cost.h), from
// normal equations summed without forming J: one block, whatever the rows,
// summed in chunks of `chunk` rows on up to `num_threads` threads, the
// chunks' sums added in row order (so that the result does not depend on
// the threads). One block also makes the curvature a decision about all
// rows: with Curvature::kFull the block stands for the full Hessian JᵀJ + S
// (CompressFullHessian) where that is within a factor 2 of JᵀJ, while a
// block of a narrow range of slips has an almost singular JᵀJ of its own
// and would fall outside. The sums of S cost a dozen multiplications a row
// beside its exp and log, summed only then.
//
// Ceres' trust-region loop evaluates the cost alone at a trial point and,
// when the step is taken, the Jacobian at that same point. The sums are
// nearly free once a row's |A·x|^P is known (its exp and log are most of
// the work), so a cost-only call sums them all and keeps them, and the
// Jacobian call at the same (bit for bit) parameters reuses them: one pass
// over the rows per iteration instead of two, with the same result.
class NormalEquationsBlockCost final : public ceres::CostFunction {
 public:
  NormalEquationsBlockCost(const ColumnSource& source,
                           std::shared_ptr<const std::vector<double>> sqrt_weights,
                           BlockParameters parameters, int64_t chunk, Curvature curvature,
                           int num_threads)
      : source_(source), sqrt_weights_(std::move(sqrt_weights)),
        parameters_(std::move(parameters)), chunk_(chunk), curvature_(curvature),
        num_threads_(num_threads) {
    set_num_residuals(static_cast<int>(parameters_.free.size()) + 1);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(parameters_.free.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::array<double, 3> p = parameters_.With(parameters[0]);
    const NormalEquations sums = SumsAt(p);
    // The compressed residuals with or without the Jacobian: a trial step's
    // cost is then rounded as the cost at the same point with the Jacobian
    // is, and Ceres' tolerance tests compare like with like.
    const int k = static_cast<int>(parameters_.free.size());
    const SquareMatrix<kSmallBlock> jtj = FreeSubmatrix(sums.jtj);
    ColumnVector<kSmallBlock> jtr(k);
    for (int i = 0; i < k; ++i) jtr[i] = sums.jtr[parameters_.free[static_cast<size_t>(i)]];
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
    if (curvature_ == Curvature::kFull) {
      CompressFullHessian(jtj, FreeSubmatrix(sums.second_order), jtr, sums.rtr, residuals, jacobian);
    } else {
      CompressNormalEquations(jtj, jtr, sums.rtr, residuals, jacobian);
    }
    return true;
  }

 private:
  // The free parameters' rows and columns of a symmetric 3 × 3 matrix held
  // as its upper triangle (00, 01, 02, 11, 12, 22).
  SquareMatrix<kSmallBlock> FreeSubmatrix(const double (&upper)[6]) const {
    static constexpr int kIndex[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    const std::vector<int>& free = parameters_.free;
    const int k = static_cast<int>(free.size());
    SquareMatrix<kSmallBlock> m(k, k);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        m(i, j) = upper[kIndex[free[static_cast<size_t>(i)]][free[static_cast<size_t>(j)]]];
      }
    }
    return m;
  }

  // The rows' normal equations at (A, B, P), from the last call's when they
  // were at the same parameters.
  NormalEquations SumsAt(const std::array<double, 3>& p) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (cached_ && p == cached_at_) return cached_sums_;
    const int64_t n_rows = source_.objective->num_rows();
    const int64_t n_chunks = (n_rows + chunk_ - 1) / chunk_;
    const auto sum = curvature_ == Curvature::kFull ? MagicTrickNewtonEquations
                                                    : MagicTrickNormalEquations;
    std::vector<NormalEquations> partial(static_cast<size_t>(n_chunks));
    ParallelFor(ThreadsFor(num_threads_, n_chunks, 1), n_chunks, [&](int, int64_t from, int64_t to) {
      Columns* columns = ThreadColumns();
      for (int64_t c = from; c < to; ++c) {
        const int64_t begin = c * chunk_;
        const int64_t end = std::min(begin + chunk_, n_rows);
        source_.Fill(begin, end, false, columns);
        partial[static_cast<size_t>(c)] =
            sum(columns->abs_x.data(), columns->w.data(), columns->y, static_cast<int>(end - begin),
                p[MagicTrick::kA], p[MagicTrick::kB], p[MagicTrick::kP]);
      }
    });
    cached_sums_ = partial[0];
    for (size_t c = 1; c < partial.size(); ++c) cached_sums_ = Add(cached_sums_, partial[c]);
    cached_at_ = p;
    cached_ = true;
    return cached_sums_;
  }

  ColumnSource source_;
  std::shared_ptr<const std::vector<double>> sqrt_weights_;  // what source_ points at
  BlockParameters parameters_;
  int64_t chunk_;
  Curvature curvature_;
  int num_threads_;
  mutable std::mutex mutex_;  // Evaluate may be called from several threads
  mutable bool cached_ = false;
  mutable std::array<double, 3> cached_at_{};
  mutable NormalEquations cached_sums_;
};

// Rows per chunk in the grid's passes: the chunk's columns stay in L1/L2.
constexpr int64_t kGridChunk = 2048;
// The (A, P) table is (Syg, Sgg) per pair per thread; beyond this many pairs
// the generic search serves.
constexpr int64_t kMaxGridPairs = 1 << 20;

// The values each of A, B, P takes in the grid (a fixed one takes one).
struct GridValues {
  std::vector<double> values[3];
};

GridValues ValuesOf(const GridSearchOptions& options) {
  GridValues grid;
  CHECK_EQ(options.fixed_values.size(), 3u);
  for (int k = 0; k < 3; ++k) grid.values[k] = {options.fixed_values[k]};
  for (const GridAxis& axis : options.axes) grid.values[axis.parameter] = axis.range.Values();
  return grid;
}

// Per (A, P) pair a·nP + p, the projection of B: `entries` holds (B*, Sgg)
// (the first pass sums (Syg, Sgg), then B* = Syg/Sgg), `minimum` χ²(B*) (the
// second pass).
struct PairTable {
  std::vector<double> entries;  // two per pair
  std::vector<double> minimum;  // χ²(B*) per pair
};

// Runs `visit(pair, a_pow, abs_x_pow, chunk, n)` for every chunk of rows in
// [begin, end) (its columns in `chunk`, built here) and every (A, P) pair,
// with |x|^P computed once per chunk and P.
template <typename Visit>
void ForEachPairAndChunk(const ColumnSource& source, const GridValues& grid, int64_t begin,
                         int64_t end, GridProgress* progress, const Visit& visit) {
  const std::vector<double>& a_values = grid.values[MagicTrick::kA];
  const std::vector<double>& p_values = grid.values[MagicTrick::kP];
  std::vector<double> abs_x_pow(kGridChunk);
  Columns chunk;
  for (int64_t first = begin; first < end; first += kGridChunk) {
    const int n = static_cast<int>(std::min(kGridChunk, end - first));
    source.Fill(first, first + n, true, &chunk);
    for (size_t ip = 0; ip < p_values.size(); ++ip) {
      AbsPowColumn(chunk.log_abs_x.data(), chunk.nonzero.data(), n, p_values[ip],
                   abs_x_pow.data());
      for (size_t ia = 0; ia < a_values.size(); ++ia) {
        visit(ia * p_values.size() + ip, AbsPowOf(a_values[ia], p_values[ip]), abs_x_pow.data(),
              chunk, n);
      }
    }
    if (progress != nullptr) progress->Update(first + n - begin, end - begin, "of the rows' sums");
  }
}

// The pair table over all rows, the rows split over the threads; partial
// sums are added in thread order.
PairTable ProjectPairs(const ColumnSource& source, const GridValues& grid, int num_threads,
                       GridProgress* progress) {
  const size_t pairs = grid.values[MagicTrick::kA].size() * grid.values[MagicTrick::kP].size();
  const int64_t n_rows = source.objective->num_rows();
  // Threads need a few dozen rows and enough work each to be worth starting.
  const int threads = std::min(ThreadsFor(num_threads, n_rows * static_cast<int64_t>(pairs), 1 << 17),
                               ThreadsFor(num_threads, n_rows, 64));
  std::vector<std::vector<double>> partial(static_cast<size_t>(threads));
  auto add_partials = [&](std::vector<double>* total) {
    total->assign(partial[0].size(), 0.0);
    for (const std::vector<double>& part : partial) {
      for (size_t i = 0; i < part.size(); ++i) (*total)[i] += part[i];
    }
  };
  PairTable table;
  ParallelFor(threads, n_rows, [&](int t, int64_t begin, int64_t end) {
    std::vector<double>& sums = partial[static_cast<size_t>(t)];
    sums.assign(2 * pairs, 0.0);
    ForEachPairAndChunk(source, grid, begin, end, t == 0 ? progress : nullptr,
                        [&](size_t pair, double a_pow, const double* abs_x_pow,
                            const Columns& chunk, int n) {
                          double syg = 0.0, sgg = 0.0;
                          ProjectionSums(abs_x_pow, chunk.w.data(), chunk.y, n, a_pow, &syg,
                                         &sgg);
                          sums[2 * pair] += syg;
                          sums[2 * pair + 1] += sgg;
                        });
  });
  add_partials(&table.entries);
  for (size_t pair = 0; pair < pairs; ++pair) {  // (Syg, Sgg) -> (B*, Sgg)
    const double sgg = table.entries[2 * pair + 1];
    table.entries[2 * pair] = sgg > 0.0 ? table.entries[2 * pair] / sgg : 0.0;
  }
  ParallelFor(threads, n_rows, [&](int t, int64_t begin, int64_t end) {
    std::vector<double>& sums = partial[static_cast<size_t>(t)];
    sums.assign(pairs, 0.0);
    ForEachPairAndChunk(source, grid, begin, end, t == 0 ? progress : nullptr,
                        [&](size_t pair, double a_pow, const double* abs_x_pow,
                            const Columns& chunk, int n) {
                          sums[pair] += ProjectedResidualSum(abs_x_pow, chunk.w.data(),
                                                             chunk.y, n, a_pow,
                                                             table.entries[2 * pair]);
                        });
  });
  add_partials(&table.minimum);
  return table;
}

// A running best over cells in loop order, with the improvements it made.
struct Scan {
  double best = std::numeric_limits<double>::infinity();
  int64_t non_finite = 0;
  std::vector<std::pair<double, int64_t>> improvements;  // (χ², cell)
};

// χ² of cells [first, last) from the pair table, in loop order.
void ScanCells(const GridSearchOptions& options, const GridValues& grid, const PairTable& table,
               int64_t first, int64_t last, GridProgress* progress, Scan* scan) {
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
    if (progress != nullptr && ((cell - first) & 0xFFFFF) == 0) {
      progress->Update(cell - first, last - first, "of the cells");
    }
    const size_t pair = static_cast<size_t>(at[MagicTrick::kA] * n_p + at[MagicTrick::kP]);
    const double offset = b_values[static_cast<size_t>(at[MagicTrick::kB])] - table.entries[2 * pair];
    const double chi2 = table.minimum[pair] + table.entries[2 * pair + 1] * offset * offset;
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

bool MagicTrickKernel::AddResidualBlocks(const Objective& objective,
                                         const std::vector<double>& params,
                                         const BlockWeights& weights,
                                         const BlockOptions& options, double* free_values,
                                         ceres::Problem* problem) const {
  if (!Serves(objective)) return false;
  const ColumnSource source{&objective, load_scaled_, weights.sqrt_weights.get(),
                            objective.scales()[0]};
  BlockParameters parameters;
  for (size_t i = 0; i < 3; ++i) parameters.values[i] = params[i];
  parameters.free = objective.free_parameters();
  const ResidualOptions& layout = objective.options().residuals;
  const int64_t n_rows = objective.num_rows();
  const int k = static_cast<int>(parameters.free.size());
  // k + 1 rows or fewer gain nothing from compression.
  if (layout.compress_blocks && n_rows > k + 1) {
    problem->AddResidualBlock(
        new NormalEquationsBlockCost(source, weights.sqrt_weights, parameters,
                                     layout.rows_per_block, options.curvature, options.num_threads),
        weights.loss, free_values);
    return true;
  }
  for (int64_t begin = 0; begin < n_rows; begin += layout.rows_per_block) {
    const int n = static_cast<int>(std::min<int64_t>(layout.rows_per_block, n_rows - begin));
    problem->AddResidualBlock(new BlockCost(source, weights.sqrt_weights, parameters, begin, n),
                              weights.loss, free_values);
  }
  return true;
}

bool MagicTrickKernel::SearchGrid(const Objective& objective, const GridSearchOptions& options,
                                  int num_threads, GridSearchSummary* summary) const {
  if (!Serves(objective)) return false;
  const GridValues grid = ValuesOf(options);
  const int64_t pairs = static_cast<int64_t>(grid.values[MagicTrick::kA].size() *
                                             grid.values[MagicTrick::kP].size());
  if (pairs > kMaxGridPairs) return false;
  const ColumnSource source{&objective, load_scaled_, objective.sqrt_row_weights(),
                            objective.scales()[0]};
  GridProgress progress(options.show_progress);
  const PairTable table = ProjectPairs(source, grid, num_threads, &progress);

  // Cell-parallel scan; each thread's improvements are filtered against the
  // running best of the cells before its range, which keeps exactly the
  // improvements of a single sequential scan.
  int64_t cells = 1;
  for (const GridAxis& axis : options.axes) cells *= axis.range.size();
  std::vector<Scan> scans(static_cast<size_t>(ThreadsFor(num_threads, cells, 1 << 18)));
  ParallelFor(static_cast<int>(scans.size()), cells, [&](int t, int64_t begin, int64_t end) {
    ScanCells(options, grid, table, begin, end, t == 0 ? &progress : nullptr,
              &scans[static_cast<size_t>(t)]);
  });
  const GridCells decode(options, options.fixed_values);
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

bool MagicTrickKernel::Residuals(const Objective& objective, const double* params, int64_t begin,
                                 int64_t end, double* residuals) const {
  if (objective.channels().size() != 1 || end - begin > std::numeric_limits<int>::max()) return false;
  Columns* columns = ThreadColumns();
  ColumnSource{&objective, load_scaled_}.Fill(begin, end, false, columns);
  const int n = static_cast<int>(end - begin);
  MagicTrickResiduals(columns->abs_x.data(), columns->w.data(), columns->y, n,
                      params[MagicTrick::kA], params[MagicTrick::kB], params[MagicTrick::kP],
                      residuals, nullptr);
  const double scale = objective.scales()[0];
  if (scale != 1.0) {
    for (int r = 0; r < n; ++r) residuals[r] *= scale;
  }
  return true;
}

}  // namespace tirefit
