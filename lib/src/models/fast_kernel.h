#ifndef TIREFIT_SRC_MODELS_FAST_KERNEL_H_
#define TIREFIT_SRC_MODELS_FAST_KERNEL_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "tirefit/solve/grid_search.h"
#include "tirefit/solve/objective.h"

namespace ceres {
class LossFunction;
class Problem;
}  // namespace ceres

namespace tirefit {

/// What one Ceres problem's residual blocks carry beyond the objective's
/// layout: per row √w_r (null: every row 1), by which each row's residuals
/// and Jacobian are multiplied, and the loss each block gets (null: none;
/// given only when every block is one row, RobustLayout::kPerRowLoss). The
/// problem takes ownership of the loss, shared by its blocks.
struct BlockWeights {
  std::shared_ptr<const std::vector<double>> sqrt_weights;
  ceres::LossFunction* loss = nullptr;
};

/// A model's hand-derived, vectorised evaluation: the fast path behind an
/// objective with Derivatives::kAnalytic (its residual blocks, its χ² and
/// residuals) and behind GridSearch. The
/// templated formula stays the reference; tests hold each kernel to it
/// (values, Jacobians, grid optima).
class FastKernel {
 public:
  virtual ~FastKernel() = default;

  /// Adds the objective's residual blocks with analytic Jacobians on the
  /// parameter block `free_values`, the other parameters at `params`, each
  /// row weighted and each block given the loss of `weights` (which hold
  /// options.reweighting already), compressed blocks standing for
  /// options.curvature where the kernel has the second derivatives (else
  /// for JᵀJ). Returns false (and adds nothing) when it cannot serve the
  /// objective.
  virtual bool AddResidualBlocks(const Objective& objective, const std::vector<double>& params,
                                 const BlockWeights& weights, const BlockOptions& options,
                                 double* free_values, ceres::Problem* problem) const = 0;

  /// Searches the grid exploiting the model's structure. Fills
  /// summary->{parameters, chi2, trace, non_finite_cells}; returns false (and
  /// touches nothing) when it cannot serve these options, so that the
  /// caller falls back to evaluating every cell.
  virtual bool SearchGrid(const Objective& objective, const GridSearchOptions& options,
                          int num_threads, GridSearchSummary* summary) const = 0;

  /// The objective's unweighted residuals s_c·(y_rc − F_c) of rows [begin, end) at
  /// `params` (every parameter), row-major as Objective::Residuals lays
  /// them out, into `residuals`; on the calling thread. Returns false (and
  /// writes nothing) when it cannot serve the objective.
  virtual bool Residuals(const Objective& objective, const double* params, int64_t begin,
                         int64_t end, double* residuals) const = 0;
};

}  // namespace tirefit

#endif  // TIREFIT_SRC_MODELS_FAST_KERNEL_H_
