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
Eigen::VectorXd EquilibrationOf(const Eigen::MatrixXd& m) {
  Eigen::VectorXd d(m.rows());
  for (int i = 0; i < m.rows(); ++i) d[i] = m(i, i) > 0.0 ? std::sqrt(m(i, i)) : 1.0;
  return d;
}

// D⁻¹·m·D⁻¹.
Eigen::MatrixXd Equilibrated(const Eigen::MatrixXd& m, const Eigen::VectorXd& d) {
  return d.cwiseInverse().asDiagonal() * m * d.cwiseInverse().asDiagonal();
}

// R_s with R_sᵀ·R_s = D⁻¹·m·D⁻¹ and c = R_s⁻ᵀ·D⁻¹·Jᵀr by Cholesky, or false
// where m is not positive definite to working precision.
bool FactorCholesky(const Eigen::MatrixXd& m, const Eigen::VectorXd& d, const Eigen::VectorXd& jtr,
                    Eigen::MatrixXd* r_factor, Eigen::VectorXd* c) {
  const Eigen::LLT<Eigen::MatrixXd> llt(Equilibrated(m, d));
  if (llt.info() != Eigen::Success) return false;
  *r_factor = llt.matrixU();
  *c = llt.matrixL().solve(jtr.cwiseQuotient(d));
  return true;
}

// Whether D⁻¹·m·D⁻¹ is positive definite to working precision.
bool PositiveDefinite(const Eigen::MatrixXd& m, const Eigen::VectorXd& d) {
  return Eigen::LLT<Eigen::MatrixXd>(Equilibrated(m, d)).info() == Eigen::Success;
}

// The k + 1 residuals (c, √max(0, rᵀr − ‖c‖²)) and, when `jacobian` is
// not null, the row-major (k + 1) × k matrix [R_s·D; 0].
void WriteCompressed(const Eigen::MatrixXd& r_factor, const Eigen::VectorXd& d,
                     const Eigen::VectorXd& c, double rtr, double* residuals, double* jacobian) {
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

void CompressNormalEquations(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr, double rtr,
                             double* residuals, double* jacobian) {
  const int k = static_cast<int>(jtj.rows());
  // Factor the equilibrated D⁻¹·JᵀJ·D⁻¹ (D² = diag JᵀJ): coefficients of
  // very different sizes (a Magic Formula's stiffness and its shifts) would
  // otherwise leave JᵀJ too ill-conditioned for Cholesky in doubles. Then
  // R = R_s·D and c = R_s⁻ᵀ·D⁻¹·Jᵀr.
  const Eigen::VectorXd d = EquilibrationOf(jtj);
  Eigen::MatrixXd r_factor = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(k);
  if (!FactorCholesky(jtj, d, jtr, &r_factor, &c)) {
    const Eigen::VectorXd scaled_jtr = jtr.cwiseQuotient(d);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Equilibrated(jtj, d));
    const Eigen::VectorXd& lambda = eigen.eigenvalues();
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

bool CompressFullHessian(const Eigen::MatrixXd& jtj, const Eigen::MatrixXd& second_order,
                         const Eigen::VectorXd& jtr, double rtr, double* residuals,
                         double* jacobian) {
  const Eigen::MatrixXd hessian = jtj + second_order;
  const Eigen::VectorXd d = EquilibrationOf(hessian);
  Eigen::MatrixXd r_factor;
  Eigen::VectorXd c;
  // Newton's curvature only where it stays within a factor 2 of Gauss-
  // Newton's in every direction, ½·JᵀJ < H < 2·JᵀJ (S a correction: the
  // eigenvalues of (JᵀJ)⁻¹·S, whose largest magnitude is Gauss-Newton's
  // linear rate of convergence, within (−½, 1)). Beyond, as along a valley
  // of parameters the data hardly tell apart, S dominates, and Newton's
  // steps are as short there as Gauss-Newton's are long. (H − ½·JᵀJ
  // positive definite makes H so: a diagonal of H that is not > 0, where
  // D holds 1, fails that test.) And ‖c‖² = (Jᵀr)ᵀ·H⁻¹·Jᵀr must not exceed
  // rᵀr, or the block's cost would not be ½rᵀr; a NaN fails that test.
  if (!PositiveDefinite(hessian - 0.5 * jtj, d) || !PositiveDefinite(2.0 * jtj - hessian, d) ||
      !FactorCholesky(hessian, d, jtr, &r_factor, &c) || !(c.squaredNorm() <= rtr)) {
    CompressNormalEquations(jtj, jtr, rtr, residuals, jacobian);
    return false;
  }
  WriteCompressed(r_factor, d, c, rtr, residuals, jacobian);
  return true;
}

void AddBlock(ceres::CostFunction* cost, bool compress, double* params, ceres::Problem* problem,
              ceres::LossFunction* loss) {
  const int k = cost->parameter_block_sizes()[0];
  if (compress && cost->num_residuals() > k + 1) {
    cost = new CompressedBlockCost(std::unique_ptr<ceres::CostFunction>(cost));
  }
  problem->AddResidualBlock(cost, loss, params);
}

}  // namespace tirefit
