#ifndef TIREFIT_SRC_MODELS_MAGIC_TRICK_SIMD_H_
#define TIREFIT_SRC_MODELS_MAGIC_TRICK_SIMD_H_

namespace tirefit {

/// SIMD loops of the Magic Trick kernel over raw columns of n rows, where
/// F = B·w / (1 + t), t = |A·x|^P, r = y − F and w = x·Fz (or x).
/// The loops are vectorised with glibc's libmvec exp/log and cloned for
/// AVX2, chosen at run time (magic_trick_simd.cc says how).

/// r and, when `jacobian` is not null, the row-major n × 3 Jacobian of r
/// with respect to (A, B, P).
void MagicTrickResiduals(const double* abs_x, const double* w, const double* y, int n, double a,
                         double b, double p, double* r, double* jacobian);

/// The block's normal equations: the upper triangle of JᵀJ as (00, 01, 02,
/// 11, 12, 22), Jᵀr and rᵀr; and, where asked for, the second-order term of
/// the Hessian of ½rᵀr, S = Σ r·∇²r, in the same layout (its (B, B) entry
/// is 0: r is linear in B), so that JᵀJ + S is that Hessian.
struct NormalEquations {
  double jtj[6] = {0, 0, 0, 0, 0, 0};
  double jtr[3] = {0, 0, 0};
  double rtr = 0.0;
  double second_order[6] = {0, 0, 0, 0, 0, 0};
};
NormalEquations MagicTrickNormalEquations(const double* abs_x, const double* w, const double* y,
                                          int n, double a, double b, double p);
/// The same with second_order summed too (Newton's model, Curvature::kFull);
/// MagicTrickNormalEquations leaves it 0.
NormalEquations MagicTrickNewtonEquations(const double* abs_x, const double* w, const double* y,
                                          int n, double a, double b, double p);

/// log_abs = ln|x| (0 where x = 0) and nonzero = (x ≠ 0), from |x|.
void LogAbsColumn(const double* abs_x, int n, double* log_abs, double* nonzero);

/// out = |x|^P (0 where x = 0), from ln|x| and the mask "x ≠ 0".
void AbsPowColumn(const double* log_abs_x, const double* nonzero, int n, double p, double* out);

/// Σ y·g and Σ g² with g = w / (1 + a_pow·abs_x_pow), the sums that project
/// B out of the grid search.
void ProjectionSums(const double* abs_x_pow, const double* w, const double* y, int n,
                    double a_pow, double* syg, double* sgg);

/// Σ (y − b·g)², g as above: χ² at one B.
double ProjectedResidualSum(const double* abs_x_pow, const double* w, const double* y, int n,
                            double a_pow, double b);

}  // namespace tirefit

#endif  // TIREFIT_SRC_MODELS_MAGIC_TRICK_SIMD_H_
