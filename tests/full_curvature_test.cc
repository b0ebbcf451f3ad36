// The full curvature (Curvature::kFull): a compressed block whose R has
// RᵀR = JᵀJ + S, S = Σ r·∇²r, with the block's cost and gradient unchanged
// (CompressFullHessian, compressed_block_cost.h); the Magic Trick kernel's
// S against the templated formula's (central differences of its gradient
// through ceres::Jet); and the cases in which a block falls back to JᵀJ.

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <ceres/crs_matrix.h>
#include <ceres/jet.h>
#include <ceres/problem.h>
#include <gtest/gtest.h>

#include "solve/compressed_block_cost.h"
#include "test_data.h"
#include "tirefit/models/magic_trick.h"

namespace tirefit {
namespace {

struct Compressed {
  bool full = false;
  Eigen::VectorXd c;  // k + 1 residuals
  Eigen::MatrixXd r;  // the top k rows of the (k + 1) × k Jacobian
};

Compressed Compress(const Eigen::MatrixXd& jtj, const Eigen::MatrixXd& s,
                        const Eigen::VectorXd& jtr, double rtr) {
  const int k = static_cast<int>(jtj.rows());
  Compressed out;
  out.c.resize(k + 1);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(k + 1, k);
  out.full = CompressFullHessian(jtj, s, jtr, rtr, out.c.data(), jacobian.data());
  EXPECT_EQ(jacobian.row(k).norm(), 0.0);
  out.r = jacobian.topRows(k);
  return out;
}

// Cost, gradient and curvature of a compressed block: ½‖c‖² = ½rᵀr,
// Rᵀc = Jᵀr and RᵀR = `curvature`.
void ExpectBlock(const Compressed& block, const Eigen::MatrixXd& curvature,
                 const Eigen::VectorXd& jtr, double rtr) {
  const double scale = curvature.cwiseAbs().maxCoeff();
  EXPECT_NEAR(block.c.squaredNorm(), rtr, 1e-13 * rtr);
  const Eigen::VectorXd gradient = block.r.transpose() * block.c.head(block.r.rows());
  for (int i = 0; i < jtr.size(); ++i) EXPECT_NEAR(gradient[i], jtr[i], 1e-12 * jtr.norm());
  const Eigen::MatrixXd product = block.r.transpose() * block.r;
  for (int i = 0; i < curvature.rows(); ++i) {
    for (int j = 0; j < curvature.cols(); ++j) {
      EXPECT_NEAR(product(i, j), curvature(i, j), 1e-12 * scale) << i << "," << j;
    }
  }
}

TEST(CompressFullHessian, CarriesTheHessianWhereItIsACorrection) {
  // JᵀJ = [[4, 1], [1, 2]], S = [[1, −0.5], [−0.5, −0.4]]: the eigenvalues
  // of (JᵀJ)⁻¹·S lie within (−½, 1) (by hand: H − ½JᵀJ = [[3, 0.5], [0.5,
  // 0.6]] and 2JᵀJ − H = [[3, 2.5], [2.5, 2.4]] both have positive
  // determinants, 1.55 and 0.95), so RᵀR = H = [[5, 0.5], [0.5, 1.6]].
  Eigen::MatrixXd jtj(2, 2), s(2, 2), h(2, 2);
  jtj << 4, 1, 1, 2;
  s << 1, -0.5, -0.5, -0.4;
  h << 5, 0.5, 0.5, 1.6;
  Eigen::VectorXd jtr(2);
  jtr << 0.3, -0.2;
  const double rtr = 10.0;
  const Compressed block = Compress(jtj, s, jtr, rtr);
  EXPECT_TRUE(block.full);
  ExpectBlock(block, h, jtr, rtr);
  // The Gauss-Newton step on the compressed block, −(RᵀR)⁻¹·Rᵀc, is
  // Newton's, −H⁻¹·Jᵀr.
  const Eigen::VectorXd step = -(block.r.transpose() * block.r).llt().solve(
      block.r.transpose() * block.c.head(2));
  const Eigen::VectorXd newton = -h.llt().solve(jtr);
  EXPECT_NEAR((step - newton).norm(), 0.0, 1e-13 * newton.norm());
}

TEST(CompressFullHessian, FallsBackToJtJWhereSDominates) {
  Eigen::MatrixXd jtj = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd jtr(2);
  jtr << 0.5, 0.25;
  const double rtr = 4.0;
  Eigen::MatrixXd s(2, 2);
  // H = diag(3, 1) is more than 2·JᵀJ along the first axis (a valley: S
  // large and positive).
  s << 2.0, 0.0, 0.0, 0.0;
  Compressed block = Compress(jtj, s, jtr, rtr);
  EXPECT_FALSE(block.full);
  ExpectBlock(block, jtj, jtr, rtr);
  // H = diag(0.4, 1): less than ½·JᵀJ along the first axis.
  s << -0.6, 0.0, 0.0, 0.0;
  block = Compress(jtj, s, jtr, rtr);
  EXPECT_FALSE(block.full);
  ExpectBlock(block, jtj, jtr, rtr);
  // H not positive definite at all.
  s << -1.5, 0.0, 0.0, 0.0;
  EXPECT_FALSE(Compress(jtj, s, jtr, rtr).full);
}

TEST(CompressFullHessian, FallsBackWhereNewtonsResidualsWouldExceedTheCost) {
  // H = 0.6·I (within the factor 2 of JᵀJ = I), Jᵀr = (1.2, 0): ‖c‖² =
  // (Jᵀr)ᵀ·H⁻¹·Jᵀr = 1.44/0.6 = 2.4 > rᵀr = 2, so the block's cost could
  // not stay ½rᵀr; with rᵀr = 3 it can.
  const Eigen::MatrixXd jtj = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd s = -0.4 * Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd jtr(2);
  jtr << 1.2, 0.0;
  Compressed block = Compress(jtj, s, jtr, 2.0);
  EXPECT_FALSE(block.full);
  ExpectBlock(block, jtj, jtr, 2.0);
  block = Compress(jtj, s, jtr, 3.0);
  EXPECT_TRUE(block.full);
  ExpectBlock(block, jtj + s, jtr, 3.0);
  EXPECT_NEAR(block.c.head(2).squaredNorm(), 2.4, 1e-14);
}

// The gradient Jᵀr and JᵀJ of ½Σr², r = y − F, of the templated formula
// through ceres::Jet, independent of the kernel's hand-derived
// derivatives.
struct JetDerivatives {
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
};

JetDerivatives DerivativesOf(const TireData& data, const Eigen::Vector3d& params) {
  using Jet = ceres::Jet<double, 3>;
  const Jet p[3] = {Jet(params[0], 0), Jet(params[1], 1), Jet(params[2], 2)};
  JetDerivatives out;
  for (int64_t row = 0; row < data.num_rows(); ++row) {
    const size_t at = static_cast<size_t>(row);
    const double inputs[2] = {data.inputs[0][at], data.inputs[1][at]};
    Jet f;
    MagicTrick()(p, inputs, AllChannels(1), &f);
    const Jet r = Jet(data.channels[0][at]) - f;
    out.gradient += r.a * r.v;
    out.jtj += r.v * r.v.transpose();
  }
  return out;
}

// The Hessian JᵀJ + S of ½Σr²: central differences of the Jets' exact
// gradient, step 1e-5 of each parameter (truncation and round-off both
// about 1e-10 of H here).
Eigen::Matrix3d HessianOf(const TireData& data, const Eigen::Vector3d& params) {
  Eigen::Matrix3d hessian;
  for (int j = 0; j < 3; ++j) {
    const double h = 1e-5 * std::abs(params[j]);
    Eigen::Vector3d up = params, down = params;
    up[j] += h;
    down[j] -= h;
    hessian.col(j) = (DerivativesOf(data, up).gradient - DerivativesOf(data, down).gradient) / (2 * h);
  }
  return 0.5 * (hessian + hessian.transpose());
}

TEST(FullCurvature, KernelBlocksCarryTheHessianOfTheFormula) {
  // On Beckman's data near the optimum (where H is within the factor 2 of
  // JᵀJ: the eigenvalues of (JᵀJ)⁻¹·S are about −0.03, 0 and 0.25) the
  // block's RᵀR (one block of all 336 rows) is the Hessian of ½χ² with the
  // full curvature, JᵀJ with Gauss-Newton's; the cost and gradient are the
  // rows' either way.
  const TireData data = testing::BeckmanData();
  const Model& model = *FindModel("magic-trick");
  const std::unique_ptr<Objective> objective = testing::MakeObjective(model, data);
  ASSERT_NE(objective, nullptr);
  const std::vector<double> params = {9.53, 30.6, 2.39};
  const Eigen::Vector3d at(params[0], params[1], params[2]);
  const JetDerivatives expected = DerivativesOf(data, at);
  const Eigen::Matrix3d hessian = HessianOf(data, at);
  // S is not small here: the test could not pass with JᵀJ in its place.
  ASSERT_GT((hessian - expected.jtj).norm(), 1e-2 * expected.jtj.norm());
  for (Curvature curvature : {Curvature::kFull, Curvature::kGaussNewton}) {
    SCOPED_TRACE(CurvatureToString(curvature));
    std::vector<double> free_values = objective->FreeValues(params);
    ceres::Problem problem;
    BlockOptions blocks;
    blocks.curvature = curvature;
    objective->AddResidualBlocks(params, free_values.data(), &problem, blocks);
    double cost = 0.0;
    std::vector<double> gradient;
    ceres::CRSMatrix jacobian;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, &gradient, &jacobian);
    ASSERT_EQ(jacobian.num_rows, 4);
    Eigen::Matrix3d rtr = Eigen::Matrix3d::Zero();
    for (int r = 0; r < jacobian.num_rows; ++r) {
      for (int a = jacobian.rows[r]; a < jacobian.rows[r + 1]; ++a) {
        for (int b = jacobian.rows[r]; b < jacobian.rows[r + 1]; ++b) {
          rtr(jacobian.cols[a], jacobian.cols[b]) += jacobian.values[a] * jacobian.values[b];
        }
      }
    }
    const double chi2 = objective->ChiSquare(params.data());
    EXPECT_NEAR(2.0 * cost, chi2, 1e-12 * chi2);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(gradient[static_cast<size_t>(i)], expected.gradient[i],
                  1e-9 * expected.gradient.norm());
    }
    const Eigen::Matrix3d& target = curvature == Curvature::kFull ? hessian : expected.jtj;
    const double tolerance = curvature == Curvature::kFull ? 1e-7 : 1e-10;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(rtr(i, j), target(i, j), tolerance * std::sqrt(target(i, i) * target(j, j)))
            << i << "," << j;
      }
    }
  }
}

}  // namespace
}  // namespace tirefit
