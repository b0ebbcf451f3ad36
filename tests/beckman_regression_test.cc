// Regression over the bundled Beckman dataset in the spirit of Ceres'
// examples/nist.cc: certified values from an independent solver, reached
// from several starts with each linear solver, judged by the log relative
// error (the number of agreeing significant digits).
//
// Certified values: bench/peers/reference_optimum.py (numpy/scipy, run as
// `/usr/bin/python3 bench/peers/reference_optimum.py`): scipy's
// least_squares (lm and trf), curve_fit, then Gauss-Newton with long-double
// residuals to a gradient of 1e-10. The scipy methods agree with these to
// 4.5e-9 relative. Newton's method in 50-digit decimal arithmetic on the
// same file agrees with them to 16 digits.

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "test_data.h"

namespace tirefit {
namespace {

constexpr double kCertified[3] = {9.5251159670456307, 30.613690624824816, 2.3920297951396838};
constexpr double kCertifiedChi2 = 28839922.61557756;
// Beckman's grid optimum, Part 29: chi2 = 2.89942e7 at (9.625, 31, 2.375).
constexpr double kGridChi2 = 2.89942e7;

double LogRelativeError(double actual, double expected) {
  const double relative = std::abs(actual - expected) / std::abs(expected);
  return relative == 0.0 ? 16.0 : -std::log10(relative);
}

struct Case {
  std::vector<double> start;
  LinearSolver solver;
  Curvature curvature = Curvature::kFull;
};

class BeckmanRegression : public ::testing::TestWithParam<Case> {};

TEST_P(BeckmanRegression, ReachesTheCertifiedOptimum) {
  const TireData data = testing::BeckmanData();
  const std::unique_ptr<Objective> objective = testing::MakeObjective(*FindModel("magic-trick"), data);
  ASSERT_NE(objective, nullptr);
  FitOptions options;
  options.linear_solver = GetParam().solver;
  options.curvature = GetParam().curvature;
  FitSummary summary;
  ASSERT_TRUE(Fit(*objective, GetParam().start, options, &summary).ok());
  EXPECT_TRUE(summary.converged) << summary.message;
  // The floor is 1e-6 relative (6 digits); ask for 7.
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(LogRelativeError(summary.parameters[i], kCertified[i]), 7.0)
        << "parameter " << i << " = " << summary.parameters[i];
  }
  EXPECT_GE(LogRelativeError(summary.chi2, kCertifiedChi2), 12.0) << summary.chi2;
  // Standard errors: reference_optimum.py's param_stderr, sqrt(diag((JᵀJ)⁻¹
  // · χ²/(n − 3))) at the certified optimum: 0.10606231481729753,
  // 0.3410684695250667, 0.029975580464244034.
  const double certified_errors[3] = {0.10606231481729753, 0.3410684695250667,
                                      0.029975580464244034};
  ASSERT_EQ(summary.standard_errors.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(LogRelativeError(summary.standard_errors[i], certified_errors[i]), 5.0)
        << "standard error " << i << " = " << summary.standard_errors[i];
  }
  // Strictly below the grid's best cell, by 0.53 %.
  EXPECT_LT(summary.chi2, kGridChi2);
  EXPECT_NEAR((kGridChi2 - summary.chi2) / kGridChi2, 0.00532, 0.00002);
}

INSTANTIATE_TEST_SUITE_P(
    StartsAndSolvers, BeckmanRegression,
    ::testing::Values(Case{{9.625, 31.0, 2.375}, LinearSolver::kDenseQr},
                      Case{{9.625, 31.0, 2.375}, LinearSolver::kDenseNormalCholesky},
                      Case{{10.0, 30.0, 2.5}, LinearSolver::kDenseQr},
                      Case{{6.0, 20.0, 1.8}, LinearSolver::kDenseQr},
                      Case{{14.0, 45.0, 3.5}, LinearSolver::kDenseNormalCholesky},
                      Case{{9.625, 31.0, 2.375}, LinearSolver::kDenseQr, Curvature::kGaussNewton},
                      Case{{6.0, 20.0, 1.8}, LinearSolver::kDenseNormalCholesky,
                           Curvature::kGaussNewton}));

TEST(BeckmanCurvature, TheFullHessianConvergesInAThirdOfGaussNewtonsIterations) {
  // The Magic Trick misses Beckman's curves by 293 N RMS: Gauss-Newton,
  // which drops Σ r·∇²r, converges linearly there (about 0.25 an
  // iteration), Newton's model quadratically. Measured: 4 against 11 from
  // the grid's best cell, 4 against 12 from (10, 30, 2.5).
  const TireData data = testing::BeckmanData();
  const std::unique_ptr<Objective> objective = testing::MakeObjective(*FindModel("magic-trick"), data);
  ASSERT_NE(objective, nullptr);
  for (const std::vector<double>& start : {std::vector<double>{9.625, 31.0, 2.375},
                                           std::vector<double>{10.0, 30.0, 2.5}}) {
    FitOptions full;
    FitOptions gauss_newton;
    gauss_newton.curvature = Curvature::kGaussNewton;
    FitSummary newton, gn;
    ASSERT_TRUE(Fit(*objective, start, full, &newton).ok());
    ASSERT_TRUE(Fit(*objective, start, gauss_newton, &gn).ok());
    EXPECT_TRUE(newton.converged && gn.converged);
    EXPECT_LE(newton.iterations, 5) << newton.message;
    EXPECT_GE(gn.iterations, 10) << gn.message;
    // The same optimum, to round-off of χ²; the standard errors are JᵀJ's
    // for both.
    EXPECT_NEAR(newton.chi2, gn.chi2, 1e-13 * gn.chi2);
    ASSERT_EQ(newton.standard_errors.size(), 3u);
    ASSERT_EQ(gn.standard_errors.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(LogRelativeError(newton.parameters[i], kCertified[i]), 8.0) << "parameter " << i;
      EXPECT_NEAR(newton.standard_errors[i], gn.standard_errors[i], 1e-7 * gn.standard_errors[i]);
    }
  }
}

}  // namespace
}  // namespace tirefit
