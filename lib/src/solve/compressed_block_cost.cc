#include "solve/compressed_block_cost.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <ceres/problem.h>
#include <glog/logging.h>

namespace tirefit {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

CompressedBlockCost::CompressedBlockCost(std::unique_ptr<ceres::CostFunction> inner)
    : inner_(std::move(inner)) {
  CHECK_EQ(inner_->parameter_block_sizes().size(), 1u);
  const int k = inner_->parameter_block_sizes()[0];
  CHECK_GT(inner_->num_residuals(), k + 1);
  set_num_residuals(k + 1);
  mutable_parameter_block_sizes()->push_back(k);
}

bool CompressedBlockCost::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  const int n = inner_->num_residuals();
  const int k = parameter_block_sizes()[0];
  Eigen::VectorXd r(n);
  Eigen::Map<Eigen::VectorXd> c(residuals, k + 1);
  if (jacobians == nullptr || jacobians[0] == nullptr) {
    // Without a Jacobian Ceres only sums the cost ½‖c‖² (a trial step):
    // (‖r‖, 0, ..., 0) has the full block's cost and spares forming J.
    if (!inner_->Evaluate(parameters, r.data(), nullptr)) return false;
    c.setZero();
    c[0] = r.norm();
    return true;
  }
  RowMajorMatrix jacobian(n, k);
  double* inner_jacobians[1] = {jacobian.data()};
  if (!inner_->Evaluate(parameters, r.data(), inner_jacobians)) return false;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(jacobian);
  const Eigen::VectorXd qt_r = qr.householderQ().adjoint() * r;
  c.head(k) = qt_r.head(k);
  c[k] = qt_r.tail(n - k).norm();
  Eigen::Map<RowMajorMatrix> compressed(jacobians[0], k + 1, k);
  compressed.setZero();
  compressed.topRows(k) = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  return true;
}

namespace {

// D with D² = diag(m) (1 where that is not > 0): the equilibration of m.
template <int kMax>
ColumnVector<kMax> EquilibrationOf(const SquareMatrix<kMax>& m) {
  ColumnVector<kMax> d(m.rows());
  for (int i = 0; i < m.rows(); ++i) d[i] = m(i, i) > 0.0 ? std::sqrt(m(i, i)) : 1.0;
  return d;
}

// D⁻¹·m·D⁻¹.
template <int kMax>
SquareMatrix<kMax> Equilibrated(const SquareMatrix<kMax>& m, const ColumnVector<kMax>& d) {
  return d.cwiseInverse().asDiagonal() * m * d.cwiseInverse().asDiagonal();
}

// R_s with R_sᵀ·R_s = D⁻¹·m·D⁻¹ and c = R_s⁻ᵀ·D⁻¹·Jᵀr by Cholesky, or false
// where m is not positive definite to working precision.
template <int kMax>
bool FactorCholesky(const SquareMatrix<kMax>& m, const ColumnVector<kMax>& d,
                    const ColumnVector<kMax>& jtr, SquareMatrix<kMax>* r_factor,
                    ColumnVector<kMax>* c) {
  const Eigen::LLT<SquareMatrix<kMax>> llt(Equilibrated(m, d));
  if (llt.info() != Eigen::Success) return false;
  *r_factor = llt.matrixU();
  *c = llt.matrixL().solve(jtr.cwiseQuotient(d));
  return true;
}

// Whether D⁻¹·m·D⁻¹ is positive definite to working precision.
template <int kMax>
bool PositiveDefinite(const SquareMatrix<kMax>& m, const ColumnVector<kMax>& d) {
  return Eigen::LLT<SquareMatrix<kMax>>(Equilibrated(m, d)).info() == Eigen::Success;
}

// The k + 1 residuals (c, √max(0, rᵀr − ‖c‖²)) and, when `jacobian` is
// not null, the row-major (k + 1) × k matrix [R_s·D; 0].
template <int kMax>
void WriteCompressed(const SquareMatrix<kMax>& r_factor, const ColumnVector<kMax>& d,
                     const ColumnVector<kMax>& c, double rtr, double* residuals, double* jacobian) {
  const int k = static_cast<int>(c.size());
  Eigen::Map<Eigen::VectorXd>(residuals, k) = c;
  residuals[k] = std::sqrt(std::max(0.0, rtr - c.squaredNorm()));
  if (jacobian != nullptr) {
    Eigen::Map<RowMajorMatrix> compressed(jacobian, k + 1, k);
    compressed.setZero();
    compressed.topRows(k) = r_factor * d.asDiagonal();
  }
}

}  // namespace

template <int kMax>
void CompressNormalEquations(const SquareMatrix<kMax>& jtj, const ColumnVector<kMax>& jtr,
                             double rtr, double* residuals, double* jacobian) {
  const int k = static_cast<int>(jtj.rows());
  // Factor the equilibrated D⁻¹·JᵀJ·D⁻¹ (D² = diag JᵀJ): coefficients of
  // very different sizes (a Magic Formula's stiffness and its shifts) would
  // otherwise leave JᵀJ too ill-conditioned for Cholesky in doubles. Then
  // R = R_s·D and c = R_s⁻ᵀ·D⁻¹·Jᵀr.
  const ColumnVector<kMax> d = EquilibrationOf(jtj);
  SquareMatrix<kMax> r_factor = SquareMatrix<kMax>::Zero(k, k);
  ColumnVector<kMax> c = ColumnVector<kMax>::Zero(k);
  if (!FactorCholesky(jtj, d, jtr, &r_factor, &c)) {
    const ColumnVector<kMax> scaled_jtr = jtr.cwiseQuotient(d);
    const Eigen::SelfAdjointEigenSolver<SquareMatrix<kMax>> eigen(Equilibrated(jtj, d));
    const ColumnVector<kMax>& lambda = eigen.eigenvalues();
    const double cutoff = 1e-14 * std::max(lambda.cwiseAbs().maxCoeff(), 1e-300);
    for (int i = 0; i < k; ++i) {
      if (lambda[i] <= cutoff) continue;
      const double root = std::sqrt(lambda[i]);
      r_factor.row(i) = root * eigen.eigenvectors().col(i).transpose();
      c[i] = eigen.eigenvectors().col(i).dot(scaled_jtr) / root;
    }
  }
  WriteCompressed(r_factor, d, c, rtr, residuals, jacobian);
}

template <int kMax>
bool CompressFullHessian(const SquareMatrix<kMax>& jtj, const SquareMatrix<kMax>& second_order,
                         const ColumnVector<kMax>& jtr, double rtr, double* residuals,
                         double* jacobian) {
  const SquareMatrix<kMax> hessian = jtj + second_order;
  const ColumnVector<kMax> d = EquilibrationOf(hessian);
  SquareMatrix<kMax> r_factor;
  ColumnVector<kMax> c;
  // Newton's curvature only where it stays within a factor 2 of Gauss-
  // Newton's in every direction, ½·JᵀJ < H < 2·JᵀJ (S a correction: the
  // eigenvalues of (JᵀJ)⁻¹·S, whose largest magnitude is Gauss-Newton's
  // linear rate of convergence, within (−½, 1)). Beyond, as along a valley
  // of parameters the data hardly tell apart, S dominates, and Newton's
  // steps are as short there as Gauss-Newton's are long. (H − ½·JᵀJ
  // positive definite makes H so: a diagonal of H that is not > 0, where
  // D holds 1, fails that test.) And ‖c‖² = (Jᵀr)ᵀ·H⁻¹·Jᵀr must not exceed
  // rᵀr, or the block's cost would not be ½rᵀr; a NaN fails that test.
  if (!PositiveDefinite<kMax>(hessian - 0.5 * jtj, d) ||
      !PositiveDefinite<kMax>(2.0 * jtj - hessian, d) ||
      !FactorCholesky(hessian, d, jtr, &r_factor, &c) || !(c.squaredNorm() <= rtr)) {
    CompressNormalEquations(jtj, jtr, rtr, residuals, jacobian);
    return false;
  }
  WriteCompressed(r_factor, d, c, rtr, residuals, jacobian);
  return true;
}

template void CompressNormalEquations<Eigen::Dynamic>(const Eigen::MatrixXd&,
                                                      const Eigen::VectorXd&, double, double*,
                                                      double*);
template void CompressNormalEquations<kSmallBlock>(const SquareMatrix<kSmallBlock>&,
                                                   const ColumnVector<kSmallBlock>&, double,
                                                   double*, double*);
template bool CompressFullHessian<Eigen::Dynamic>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                  const Eigen::VectorXd&, double, double*,
                                                  double*);
template bool CompressFullHessian<kSmallBlock>(const SquareMatrix<kSmallBlock>&,
                                               const SquareMatrix<kSmallBlock>&,
                                               const ColumnVector<kSmallBlock>&, double, double*,
                                               double*);

void AddBlock(ceres::CostFunction* cost, bool compress, double* params, ceres::Problem* problem,
              ceres::LossFunction* loss) {
  const int k = cost->parameter_block_sizes()[0];
  if (compress && cost->num_residuals() > k + 1) {
    cost = new CompressedBlockCost(std::unique_ptr<ceres::CostFunction>(cost));
  }
  problem->AddResidualBlock(cost, loss, params);
}

}  // namespace tirefit
