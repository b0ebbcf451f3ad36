#ifndef TIREFIT_SRC_MODELS_MAGIC_TRICK_KERNEL_H_
#define TIREFIT_SRC_MODELS_MAGIC_TRICK_KERNEL_H_

#include "models/fast_kernel.h"

namespace tirefit {

/// The Magic Trick, F = B·w / (1 + |A·x|^P) with w = x·Fz (load-scaled) or
/// w = x (unscaled), evaluated over columns in SIMD loops (magic_trick_simd.h).
///
/// Derivatives of r = y − F, with t = |A·x|^P and D = 1 + t, g = w/D:
///     ∂r/∂A = B·g·P·t / (A·D)        (0 where A·x = 0)
///     ∂r/∂B = −g
///     ∂r/∂P = B·g·t·ln|A·x| / D      (0 where A·x = 0)
///
/// The grid search projects out B, in which F is linear: for fixed (A, P),
///     χ²(B) = χ²(B*) + Sgg·(B − B*)²,  B* = Syg/Sgg, Syg = Σ y·g, Sgg = Σ g²,
/// so every B of an axis costs O(1) once (A, P) has cost two passes over the
/// data (the sums, then χ²(B*) = Σ (y − B*·g)², which keeps the digits that
/// Syy − 2·B·Syg + B²·Sgg would cancel); and |A·x|^P = |A|^P·|x|^P, so |x|^P
/// is computed once per P and chunk of rows.
class MagicTrickKernel final : public FastKernel {
 public:
  explicit MagicTrickKernel(bool load_scaled) : load_scaled_(load_scaled) {}

  /// Serves objectives of the one channel, at any scale and row weights
  /// (folded into the columns of w and y).
  bool AddResidualBlocks(const Objective& objective, const std::vector<double>& params,
                         const BlockWeights& weights, const BlockOptions& options,
                         double* free_values, ceres::Problem* problem) const override;
  bool SearchGrid(const Objective& objective, const GridSearchOptions& options, int num_threads,
                  GridSearchSummary* summary) const override;
  /// Serves objectives of the one channel, at any scale.
  bool Residuals(const Objective& objective, const double* params, int64_t begin, int64_t end,
                 double* residuals) const override;

 private:
  bool load_scaled_;
};

}  // namespace tirefit

#endif  // TIREFIT_SRC_MODELS_MAGIC_TRICK_KERNEL_H_
