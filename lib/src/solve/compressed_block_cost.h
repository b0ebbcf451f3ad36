#ifndef TIREFIT_SRC_SOLVE_COMPRESSED_BLOCK_COST_H_
#define TIREFIT_SRC_SOLVE_COMPRESSED_BLOCK_COST_H_

#include <memory>

#include <Eigen/Core>
#include <ceres/cost_function.h>

namespace ceres {
class LossFunction;
class Problem;
}  // namespace ceres

namespace tirefit {

/// A residual block of n residuals on one parameter block of k parameters,
/// replaced by an equivalent block of k + 1 residuals.
///
/// With the thin QR factorisation J = Q·R of the block's n × k Jacobian, the
/// block's residual r is replaced by
///
///     c = (Qᵀ·r, ‖r − Q·Qᵀ·r‖)   with Jacobian   J_c = [R; 0],
///
/// so that ½‖c‖² = ½‖r‖², J_cᵀ·c = Jᵀ·r and J_cᵀ·J_c = Jᵀ·J: the cost, the
/// gradient and the Gauss-Newton Hessian are those of the full block, and a
/// Levenberg-Marquardt or dogleg step is the same step, while Ceres' linear
/// algebra sees k + 1 rows instead of n. Householder QR (not the normal
/// equations) keeps it as well conditioned as J itself. Evaluated without
/// a Jacobian (Ceres' trial steps, which need only the cost), it returns
/// (‖r‖, 0, ..., 0) and never forms J.
class CompressedBlockCost final : public ceres::CostFunction {
 public:
  /// `inner` must have one parameter block, of `k` parameters, and more than
  /// k + 1 residuals.
  explicit CompressedBlockCost(std::unique_ptr<ceres::CostFunction> inner);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::unique_ptr<ceres::CostFunction> inner_;
};

/// A k × k matrix and a k-vector, k at most kMax: without a heap allocation
/// when kMax is a number, any k (Eigen::MatrixXd, Eigen::VectorXd) when it
/// is Eigen::Dynamic. A compression makes some thirty of them, and as
/// MatrixXd those were most of the allocations of a small fit.
template <int kMax>
using SquareMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMax, kMax>;
template <int kMax>
using ColumnVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMax, 1>;

/// The largest block the compressions below hold without allocating (the
/// Magic Trick's A, B and P); they serve any size as Eigen::Dynamic.
constexpr int kSmallBlock = 3;

/// The compressed residuals of a block from its normal equations: with
/// RᵀR = JᵀJ (Cholesky; where JᵀJ is singular, R = Λ^½·Vᵀ from its
/// eigen-decomposition, zero rows for zero eigenvalues), writes the k + 1
/// residuals c = (R⁻ᵀ·Jᵀr, √max(0, rᵀr − ‖R⁻ᵀ·Jᵀr‖²)) and, when `jacobian`
/// is not null, the row-major (k + 1) × k matrix [R; 0]. Cheaper than QR
/// when the kernel can sum JᵀJ without forming J. JᵀJ is equilibrated by
/// its diagonal before it is factored, so that only the correlation of the
/// parameters, not their scales, costs the normal equations digits.
/// Instantiated for kMax = Eigen::Dynamic and kSmallBlock.
template <int kMax>
void CompressNormalEquations(const SquareMatrix<kMax>& jtj, const ColumnVector<kMax>& jtr,
                             double rtr, double* residuals, double* jacobian);

/// Newton's model of the block in the same form: R with RᵀR = H = JᵀJ + S,
/// the Hessian of ½rᵀr (S = Σ r·∇²r, its second-order term), and c =
/// R⁻ᵀ·Jᵀr, c_k = √(rᵀr − ‖c‖²). The block keeps its cost ½rᵀr and its
/// gradient Jᵀr, and the Gauss-Newton model of the compressed block,
/// ½‖c + R·δ‖² = ½rᵀr + (Jᵀr)ᵀ·δ + ½δᵀ·H·δ, is Newton's model of the rows: a
/// step on it converges quadratically where the rows' residuals at the
/// optimum are large (the model does not fit the data exactly), where the
/// Gauss-Newton model, which drops S, converges only linearly. Used where
/// ½·JᵀJ < H < 2·JᵀJ (both equilibrated) and ‖c‖² ≤ rᵀr; elsewhere (far
/// from the optimum, along a valley of parameters the data hardly tell
/// apart) the block is compressed as CompressNormalEquations does and false
/// is returned.
/// Instantiated for kMax = Eigen::Dynamic and kSmallBlock.
template <int kMax>
bool CompressFullHessian(const SquareMatrix<kMax>& jtj, const SquareMatrix<kMax>& second_order,
                         const ColumnVector<kMax>& jtr, double rtr, double* residuals,
                         double* jacobian);

/// Adds `cost` (one parameter block, `params`) to `problem`, compressed when
/// `compress` is set and the block has more than k + 1 residuals, with
/// `loss` (may be null; the problem owns it). Takes ownership of `cost`.
void AddBlock(ceres::CostFunction* cost, bool compress, double* params, ceres::Problem* problem,
              ceres::LossFunction* loss = nullptr);

}  // namespace tirefit

#endif  // TIREFIT_SRC_SOLVE_COMPRESSED_BLOCK_COST_H_
