#include "models/magic_formula_kernel.h"

#include <algorithm>
#include <array>
#include <memory>

#include <Eigen/Core>
#include <ceres/cost_function.h>
#include <ceres/problem.h>

#include "models/magic_formula_simd.h"
#include "solve/compressed_block_cost.h"
#include "solve/gram.h"

namespace tirefit {
namespace {

// Rows per pass of the SIMD loops: the pass's gradient rows stay in L2.
constexpr int kChunk = 512;

// The objective's data as the kernel reads them: input columns, per fitted
// channel its force, scale and measurements, and per row √w (empty: 1).
struct Columns {
  std::vector<double> fz, kappa, alpha, gamma, dpi;
  std::vector<bool> lateral;                 // per fitted channel: fy, else fx
  std::vector<double> scales;
  std::vector<const double*> measured;
  std::vector<double> sqrt_weights;
};

// The columns of rows [begin, end) (index 0 is row `begin`), with the rows'
// √w from `sqrt_weights` (indexed by row; null: unweighted).
std::shared_ptr<const Columns> MakeColumns(const Objective& objective, int64_t begin, int64_t end,
                                           const std::vector<double>* sqrt_weights = nullptr) {
  auto columns = std::make_shared<Columns>();
  const PreparedInputs& inputs = objective.inputs();
  const size_t n = static_cast<size_t>(end - begin);
  for (std::vector<double>* column : {&columns->fz, &columns->kappa, &columns->alpha,
                                      &columns->gamma, &columns->dpi}) {
    column->resize(n);
  }
  for (size_t r = 0; r < n; ++r) {
    const double* row = inputs.row(begin + static_cast<int64_t>(r));
    columns->fz[r] = row[MagicFormula::kFz];
    columns->kappa[r] = row[MagicFormula::kKappa];
    columns->alpha[r] = row[MagicFormula::kAlpha];
    columns->gamma[r] = row[MagicFormula::kGamma];
    columns->dpi[r] = row[MagicFormula::kDpi];
  }
  for (size_t i = 0; i < objective.channels().size(); ++i) {
    const int channel = objective.channels()[i];
    columns->lateral.push_back(channel == MagicFormula::kFy);
    columns->scales.push_back(objective.scales()[i]);
    columns->measured.push_back(objective.data().channels[static_cast<size_t>(channel)].data() + begin);
  }
  if (sqrt_weights != nullptr) {
    columns->sqrt_weights.assign(sqrt_weights->begin() + begin, sqrt_weights->begin() + end);
  }
  return columns;
}

// Whether the kernel computes the objective's channels: fx and fy.
bool Serves(const Objective& objective) {
  return std::all_of(objective.channels().begin(), objective.channels().end(), [](int channel) {
    return channel == MagicFormula::kFx || channel == MagicFormula::kFy;
  });
}

// For each coefficient of a force's list (kLateralParameters, ...), the
// row of the gradient it goes to: its position among the free parameters,
// or k (a spare row) when it is fixed.
template <size_t kSize>
std::vector<int> RowsOf(const std::array<int, kSize>& force_parameters, const std::vector<int>& free) {
  std::vector<int> rows;
  for (int parameter : force_parameters) {
    const auto it = std::find(free.begin(), free.end(), parameter);
    rows.push_back(static_cast<int>(it - free.begin()));  // free.size() where it is not free
  }
  return rows;
}

// Free positions whose parameter a force does not read: their gradient rows
// stay 0.
template <size_t kSize>
std::vector<int> UnreadRows(const std::array<int, kSize>& force_parameters, const std::vector<int>& free) {
  std::vector<int> rows;
  for (size_t j = 0; j < free.size(); ++j) {
    if (std::find(force_parameters.begin(), force_parameters.end(), free[j]) == force_parameters.end()) {
      rows.push_back(static_cast<int>(j));
    }
  }
  return rows;
}

// What one block shares with its evaluations.
struct Block {
  std::shared_ptr<const Columns> columns;
  int64_t begin = 0;
  int n = 0;
  std::vector<double> values;  // every parameter; free ones replaced per evaluation
  std::vector<int> free;
  std::vector<int> lateral_rows, longitudinal_rows;      // RowsOf
  std::vector<int> lateral_unread, longitudinal_unread;  // UnreadRows
  bool mf52 = false;
  double fz_nominal = 0.0;
  std::vector<bool> combined;  // per fitted channel: some row of the block leaves pure slip
};

// Work space of the chunk loop: one per thread, grown to the largest free
// set it has served and reused, so that evaluations neither allocate nor
// touch fresh pages (which costs more than the arithmetic on some VMs).
struct Scratch {
  std::vector<double> force, residuals, gradient;

  static Scratch& ForThisThread(size_t free) {
    thread_local Scratch scratch;
    const size_t size = static_cast<size_t>(kChunk) * (free + 1);
    if (scratch.gradient.size() < size) scratch.gradient.resize(size);
    if (scratch.force.size() < static_cast<size_t>(kChunk)) {
      scratch.force.resize(kChunk);
      scratch.residuals.resize(kChunk);
    }
    return scratch;
  }
};

// Multiplies the chunk's `rows` residuals and each of the k gradient rows
// (when not null) by the rows' √w.
void Weigh(const double* sqrt_weights, int rows, size_t k, double* residuals, double* gradient) {
  for (int r = 0; r < rows; ++r) residuals[r] *= sqrt_weights[r];
  for (size_t j = 0; gradient != nullptr && j < k; ++j) {
    double* row = gradient + j * static_cast<size_t>(rows);
    for (int r = 0; r < rows; ++r) row[r] *= sqrt_weights[r];
  }
}

// Calls visit(chunk_begin, chunk_rows, channel, scale, residuals, gradient)
// for every chunk of the block and fitted channel, with the chunk's
// residuals √w·s·(y − F) and (when wanted) the gradient of √w·F as k rows
// of chunk_rows values (row j: √w·dF / d free parameter j); the residuals'
// Jacobian is −s times it.
template <typename Visit>
void ForEachChunk(const Block& block, const double* free_values, bool jacobian, const Visit& visit) {
  Scratch* scratch = &Scratch::ForThisThread(block.free.size());
  std::vector<double> params = block.values;
  for (size_t j = 0; j < block.free.size(); ++j) params[static_cast<size_t>(block.free[j])] = free_values[j];
  const Columns& c = *block.columns;
  double* force = scratch->force.data();
  double* residuals = scratch->residuals.data();
  double* gradient = scratch->gradient.data();
  for (int64_t first = block.begin; first < block.begin + block.n; first += kChunk) {
    const int rows = static_cast<int>(std::min<int64_t>(kChunk, block.begin + block.n - first));
    const size_t at = static_cast<size_t>(first);
    const ForceColumns columns{c.fz.data() + at, c.kappa.data() + at, c.alpha.data() + at,
                               c.gamma.data() + at, c.dpi.data() + at};
    for (size_t i = 0; i < c.lateral.size(); ++i) {
      const bool lateral = c.lateral[i];
      if (jacobian) {
        for (int j : lateral ? block.lateral_unread : block.longitudinal_unread) {
          std::fill(gradient + static_cast<size_t>(j) * static_cast<size_t>(rows),
                    gradient + static_cast<size_t>(j + 1) * static_cast<size_t>(rows), 0.0);
        }
      }
      const ForceVariant variant{lateral, block.mf52, block.combined[i]};
      MagicFormulaForceRows(columns, rows, params.data(), block.fz_nominal, variant, force,
                            jacobian ? gradient : nullptr,
                            lateral ? block.lateral_rows.data() : block.longitudinal_rows.data());
      const double scale = c.scales[i];
      const double* y = c.measured[i] + at;
      for (int r = 0; r < rows; ++r) residuals[r] = scale * (y[r] - force[r]);
      if (!c.sqrt_weights.empty()) Weigh(c.sqrt_weights.data() + at, rows, block.free.size(),
                                         residuals, jacobian ? gradient : nullptr);
      visit(first, rows, static_cast<int>(i), scale, residuals, jacobian ? gradient : nullptr);
    }
  }
}

// The block compressed to k + 1 residuals from its normal equations.
class NormalEquationsCost final : public ceres::CostFunction {
 public:
  explicit NormalEquationsCost(Block block) : block_(std::move(block)) {
    set_num_residuals(static_cast<int>(block_.free.size()) + 1);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(block_.free.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int k = static_cast<int>(block_.free.size());
    const bool jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(k, k);
    Eigen::VectorXd jtr = Eigen::VectorXd::Zero(k);
    double rtr = 0.0;
    ForEachChunk(block_, parameters[0], jacobian,
                 [&](int64_t, int rows, int, double scale, const double* r, const double* g) {
                   const Eigen::Map<const Eigen::VectorXd> rv(r, rows);
                   rtr += rv.squaredNorm();
                   if (g == nullptr) return;
                   // k × rows, row-major: row j is dF/dθ_j over the chunk; J = −s·G.
                   const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                                        Eigen::RowMajor>> gm(g, k, rows);
                   AddScaledGram(g, k, rows, scale * scale, jtj.data());
                   jtr.noalias() -= scale * (gm * rv);
                 });
    if (!jacobian) {  // a trial step: only the cost counts (compressed_block_cost.h)
      std::fill(residuals, residuals + k + 1, 0.0);
      residuals[0] = std::sqrt(rtr);
      return true;
    }
    jtj.triangularView<Eigen::StrictlyUpper>() = jtj.transpose();
    CompressNormalEquations(jtj, jtr, rtr, residuals, jacobians[0]);
    return true;
  }

 private:
  Block block_;
};

// The block's residuals as they are, row by row (the channels of a row
// together, as Objective lays them out).
class RowsCost final : public ceres::CostFunction {
 public:
  explicit RowsCost(Block block) : block_(std::move(block)) {
    set_num_residuals(block_.n * static_cast<int>(block_.columns->lateral.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(block_.free.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const size_t k = block_.free.size();
    const size_t channels = block_.columns->lateral.size();
    const bool jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    ForEachChunk(block_, parameters[0], jacobian,
                 [&](int64_t first, int rows, int channel, double scale, const double* r,
                     const double* g) {
                   for (int row = 0; row < rows; ++row) {
                     const size_t index = static_cast<size_t>(first - block_.begin + row) * channels +
                                          static_cast<size_t>(channel);
                     residuals[index] = r[row];
                     if (g == nullptr) continue;
                     for (size_t p = 0; p < k; ++p) {
                       jacobians[0][index * k + p] =
                           -scale * g[p * static_cast<size_t>(rows) + static_cast<size_t>(row)];
                     }
                   }
                 });
    return true;
  }

 private:
  Block block_;
};

// Rows [begin, begin + n) of `columns` as a block, the free parameters
// those of `free`, the others at `params`.
Block MakeBlock(std::shared_ptr<const Columns> columns, int64_t begin, int n,
                const std::vector<double>& params, const std::vector<int>& free, bool mf52,
                double fz_nominal) {
  Block block;
  block.begin = begin;
  block.n = n;
  block.values = params;
  block.free = free;
  block.lateral_rows = RowsOf(kLateralParameters, free);
  block.longitudinal_rows = RowsOf(kLongitudinalParameters, free);
  block.lateral_unread = UnreadRows(kLateralParameters, free);
  block.longitudinal_unread = UnreadRows(kLongitudinalParameters, free);
  block.mf52 = mf52;
  block.fz_nominal = fz_nominal;
  for (bool lateral : columns->lateral) {
    // Fy leaves pure slip where κ ≠ 0, Fx where α ≠ 0.
    const std::vector<double>& other = lateral ? columns->kappa : columns->alpha;
    block.combined.push_back(std::any_of(other.begin() + begin, other.begin() + begin + n,
                                         [](double v) { return v != 0.0; }));
  }
  block.columns = std::move(columns);
  return block;
}

}  // namespace

bool MagicFormulaKernel::AddResidualBlocks(const Objective& objective,
                                           const std::vector<double>& params,
                                           const BlockWeights& weights,
                                           const BlockOptions& /*JᵀJ only, Ceres' threads*/,
                                           double* free_values, ceres::Problem* problem) const {
  if (!Serves(objective)) return false;
  const std::shared_ptr<const Columns> columns =
      MakeColumns(objective, 0, objective.num_rows(), weights.sqrt_weights.get());
  const ResidualOptions& options = objective.options().residuals;
  const std::vector<int>& free = objective.free_parameters();
  const int k = static_cast<int>(free.size());
  for (int64_t begin = 0; begin < objective.num_rows(); begin += options.rows_per_block) {
    const int n = static_cast<int>(std::min<int64_t>(options.rows_per_block, objective.num_rows() - begin));
    Block block = MakeBlock(columns, begin, n, params, free, mf52_, fz_nominal_);
    const int residuals = n * static_cast<int>(columns->lateral.size());
    ceres::CostFunction* cost = options.compress_blocks && residuals > k + 1
                                    ? static_cast<ceres::CostFunction*>(new NormalEquationsCost(std::move(block)))
                                    : new RowsCost(std::move(block));
    problem->AddResidualBlock(cost, weights.loss, free_values);
  }
  return true;
}

bool MagicFormulaKernel::Residuals(const Objective& objective, const double* params, int64_t begin,
                                   int64_t end, double* residuals) const {
  if (!Serves(objective)) return false;
  const std::vector<double> values(params, params + objective.info().num_parameters());
  const Block block = MakeBlock(MakeColumns(objective, begin, end), 0, static_cast<int>(end - begin),
                                values, {}, mf52_, fz_nominal_);
  const size_t channels = objective.channels().size();
  ForEachChunk(block, nullptr, false,
               [&](int64_t first, int rows, int channel, double, const double* r, const double*) {
                 for (int row = 0; row < rows; ++row) {
                   residuals[static_cast<size_t>(first + row) * channels + static_cast<size_t>(channel)] = r[row];
                 }
               });
  return true;
}

}  // namespace tirefit
