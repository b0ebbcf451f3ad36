#ifndef TIREFIT_SRC_MODELS_MAGIC_FORMULA_KERNEL_H_
#define TIREFIT_SRC_MODELS_MAGIC_FORMULA_KERNEL_H_

#include <cstdint>
#include <vector>

#include "models/fast_kernel.h"
#include "tirefit/models/magic_formula.h"

namespace tirefit {

/// The Magic Formula's forces Fx and Fy with hand-derived reverse-mode
/// derivatives, evaluated over columns of rows in SIMD loops
/// (magic_formula_simd.h): the fast path of a fit of fx and/or fy (an
/// objective that fits mz falls back to automatic differentiation, which
/// stays the reference the tests hold this kernel to). Each residual block
/// reaches Ceres compressed from its normal equations (k + 1 residuals;
/// compressed_block_cost.h), or, uncompressed, as its rows.
class MagicFormulaKernel final : public FastKernel {
 public:
  MagicFormulaKernel(MagicFormulaVersion version, double fz_nominal)
      : mf52_(version == MagicFormulaVersion::kMf52), fz_nominal_(fz_nominal) {}

  bool AddResidualBlocks(const Objective& objective, const std::vector<double>& params,
                         const BlockWeights& weights, const BlockOptions& options,
                         double* free_values, ceres::Problem* problem) const override;
  bool Residuals(const Objective& objective, const double* params, int64_t begin, int64_t end,
                 double* residuals) const override;

  /// The plain search serves Magic Formula grids: there is no structure to
  /// exploit beyond the formula itself.
  bool SearchGrid(const Objective&, const GridSearchOptions&, int, GridSearchSummary*) const override {
    return false;
  }

 private:
  bool mf52_;
  double fz_nominal_;
};

}  // namespace tirefit

#endif  // TIREFIT_SRC_MODELS_MAGIC_FORMULA_KERNEL_H_
