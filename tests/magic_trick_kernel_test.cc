// The Magic Trick's vectorised kernel against the templated formula it
// speeds up: residuals and Jacobians against ceres::Jet, fits against the
// auto-diff fit, structured grid searches against the plain one.

#include <cmath>

#include <ceres/crs_matrix.h>
#include <ceres/problem.h>
#include <gtest/gtest.h>

#include "test_data.h"

namespace tirefit {
namespace {

// Residuals and Jacobian of every row, evaluated through a Ceres problem
// built with the given derivatives.
void EvaluateProblem(const Model& model, const FitData& data, Derivatives derivatives,
                     std::vector<double> params, std::vector<double>* residuals,
                     ceres::CRSMatrix* jacobian) {
  ceres::Problem problem;
  ResidualOptions options;
  options.rows_per_block = 7;  // an odd size, and a short last block
  options.derivatives = derivatives;
  options.compress_blocks = false;
  model.AddResiduals(data, options, params.data(), &problem);
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, residuals, nullptr, jacobian);
}

FitData MixedRows(bool with_load) {
  // Negative, zero and positive slips, tiny and large loads.
  FitData data;
  data.num_inputs = with_load ? 2 : 1;
  data.load_input = with_load ? 1 : -1;
  const double slips[] = {-0.3, -0.1, -1e-6, 0.0, 2e-5, 0.04, 0.1039, 0.25, 0.9};
  for (double x : slips) {
    for (double fz : {0.0, 1.0, 3500.0, 9000.0}) {
      data.inputs.push_back(x);
      if (with_load) data.inputs.push_back(fz);
      data.y.push_back(1000.0 * x + fz * 0.1);
      if (!with_load) break;
    }
  }
  return data;
}

void ExpectKernelMatchesJet(const std::string& model_name, const std::vector<double>& params) {
  const Model& model = *FindModel(model_name);
  const FitData data = MixedRows(model.info().num_inputs() == 2);
  std::vector<double> r_fast, r_jet;
  ceres::CRSMatrix j_fast, j_jet;
  EvaluateProblem(model, data, Derivatives::kAnalytic, params, &r_fast, &j_fast);
  EvaluateProblem(model, data, Derivatives::kAutomatic, params, &r_jet, &j_jet);
  ASSERT_EQ(r_fast.size(), r_jet.size());
  for (size_t i = 0; i < r_fast.size(); ++i) {
    EXPECT_NEAR(r_fast[i], r_jet[i], 1e-12 * std::max(1.0, std::abs(r_jet[i]))) << "row " << i;
  }
  ASSERT_EQ(j_fast.values.size(), j_jet.values.size());
  ASSERT_EQ(j_fast.cols, j_jet.cols);
  for (size_t i = 0; i < j_fast.values.size(); ++i) {
    ASSERT_TRUE(std::isfinite(j_fast.values[i])) << "entry " << i;
    EXPECT_NEAR(j_fast.values[i], j_jet.values[i], 1e-12 * std::max(1.0, std::abs(j_jet.values[i])))
        << "entry " << i << " (row " << i / 3 << ", parameter " << i % 3 << ")";
  }
}

TEST(MagicTrickKernel, ResidualsAndJacobianMatchAutoDiff) {
  ExpectKernelMatchesJet("magic-trick", {9.625, 31.0, 2.375});
  ExpectKernelMatchesJet("magic-trick", {3.0, 12.0, 1.25});
  ExpectKernelMatchesJet("magic-trick", {-7.5, 40.0, 4.0});
  ExpectKernelMatchesJet("magic-trick-unscaled", {9.625, 1e5, 2.375});
}

TEST(MagicTrickKernel, AnalyticFitReachesTheAutoDiffOptimum) {
  for (const std::string name : {"magic-trick", "magic-trick-unscaled"}) {
    const Model& model = *FindModel(name);
    const FitData data = name == "magic-trick"
                             ? testing::BeckmanData()
                             : testing::SyntheticData(name, {8.0, 2e5, 2.2}, {{-0.3, 0.3, 0.005}},
                                                      30.0, 3);
    FitOptions options;
    options.residuals.derivatives = Derivatives::kAnalytic;
    FitSummary fast, reference;
    ASSERT_TRUE(Fit(model, data, options, &fast).ok());
    options.residuals.derivatives = Derivatives::kAutomatic;
    ASSERT_TRUE(Fit(model, data, options, &reference).ok());
    EXPECT_TRUE(fast.converged && reference.converged);
    for (int i = 0; i < 3; ++i) {
      // To the resolution of χ² in doubles (see fit_test.cc).
      EXPECT_NEAR(fast.parameters[i], reference.parameters[i], 2e-8 * std::abs(reference.parameters[i]))
          << name << " parameter " << i;
    }
    EXPECT_NEAR(fast.chi2, reference.chi2, 1e-12 * reference.chi2);
  }
}

void ExpectSameSearch(const std::string& model_name, const FitData& data,
                      GridSearchOptions options) {
  const Model& model = *FindModel(model_name);
  GridSearchSummary fast, plain;
  options.use_fast_kernel = true;
  ASSERT_TRUE(GridSearch(model, data, options, &fast).ok());
  options.use_fast_kernel = false;
  ASSERT_TRUE(GridSearch(model, data, options, &plain).ok());
  EXPECT_EQ(fast.parameters, plain.parameters);
  EXPECT_EQ(fast.chi2, plain.chi2);  // both report the formula's χ² of the best cell
  EXPECT_EQ(fast.cells, plain.cells);
  EXPECT_EQ(fast.evaluations, plain.evaluations);
  ASSERT_EQ(fast.trace.size(), plain.trace.size());
  for (size_t i = 0; i < fast.trace.size(); ++i) {
    EXPECT_EQ(fast.trace[i].parameters, plain.trace[i].parameters) << "improvement " << i;
    // B projected out: χ²(B*) + Sgg·(B − B*)² instead of Σ(y − B·g)², two
    // sums of non-negative terms, each good to a few ulps per row.
    EXPECT_NEAR(fast.trace[i].chi2, plain.trace[i].chi2, 1e-12 * plain.trace[i].chi2);
  }
}

TEST(MagicTrickKernel, GridSearchMatchesThePlainSearch) {
  const FitData beckman = testing::BeckmanData();
  ExpectSameSearch("magic-trick", beckman, testing::BeckmanGrid());

  // Other loop orders, a fixed B, a fixed A and P, single-value axes.
  GridSearchOptions p_outer;
  p_outer.axes = {{2, {1.5, 3.5, 0.25}}, {0, {6.0, 12.0, 0.5}}, {1, {25.0, 35.0, 1.0}}};
  ExpectSameSearch("magic-trick", beckman, p_outer);
  GridSearchOptions fixed_b;
  fixed_b.axes = {{0, {8.0, 11.0, 0.1}}, {2, {2.0, 2.8, 0.05}}};
  fixed_b.fixed_values = {0.0, 30.6, 0.0};
  ExpectSameSearch("magic-trick", beckman, fixed_b);
  // P through 0 and below (|u|^0 = 1, |u|^-1 = 1/|u|, and AbsPow's 0 at
  // u = 0), A through 0.
  GridSearchOptions odd_exponents;
  odd_exponents.axes = {{0, {0.0, 12.0, 1.5}}, {2, {-1.0, 3.0, 0.5}}, {1, {28.0, 32.0, 1.0}}};
  ExpectSameSearch("magic-trick", beckman, odd_exponents);
  GridSearchOptions only_b;
  only_b.axes = {{1, {20.0, 40.0, 0.01}}};
  only_b.fixed_values = {9.5, 0.0, 2.4};
  ExpectSameSearch("magic-trick", beckman, only_b);

  const FitData unscaled = testing::SyntheticData("magic-trick-unscaled", {8.0, 2e5, 2.2},
                                                  {{-0.3, 0.3, 0.01}}, 50.0, 11);
  GridSearchOptions unscaled_grid;
  unscaled_grid.axes = {{0, {6.0, 10.0, 0.25}}, {1, {1.5e5, 2.5e5, 5e3}}, {2, {1.8, 2.6, 0.1}}};
  ExpectSameSearch("magic-trick-unscaled", unscaled, unscaled_grid);
}

TEST(MagicTrickKernel, GridSearchMatchesOnLargeDataAcrossThreads) {
  // More rows than one chunk of the kernel, split across threads.
  const FitData data = testing::SyntheticData("magic-trick", {9.0, 29.0, 2.3},
                                              {{-0.2, 0.2, 0.001}, {100.0, 8000.0, 700.0}}, 40.0);
  GridSearchOptions options;
  options.axes = {{0, {8.5, 9.5, 0.125}}, {1, {28.0, 30.0, 0.25}}, {2, {2.0, 2.6, 0.1}}};
  options.num_threads = 2;
  ExpectSameSearch("magic-trick", data, options);
}

}  // namespace
}  // namespace tirefit
