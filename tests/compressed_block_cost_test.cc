// Block compression: a block of n residuals replaced by its QR factor (or,
// in the Magic Trick's kernel, the Cholesky factor of its normal equations)
// must give Ceres the same cost, gradient and Gauss-Newton Hessian; and
// evaluated without a Jacobian (a trial step) the same cost, from a vector
// of the same norm (compressed_block_cost.h).

#include "solve/compressed_block_cost.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Core>
#include <ceres/crs_matrix.h>
#include <ceres/problem.h>
#include <gtest/gtest.h>

#include "test_data.h"
#include "tirefit/models/pacejka89_fx.h"

namespace tirefit {
namespace {

using testing::MakeObjective;

struct Evaluation {
  double cost = 0.0;
  std::vector<double> gradient;
  Eigen::MatrixXd hessian;  // JᵀJ
  int num_residuals = 0;
};

ObjectiveOptions Options(Derivatives derivatives, bool compress, std::vector<bool> free = {}) {
  ObjectiveOptions options;
  options.residuals.rows_per_block = 50;
  options.residuals.derivatives = derivatives;
  options.residuals.compress_blocks = compress;
  options.free = std::move(free);
  return options;
}

Evaluation Evaluate(const Objective& objective, const std::vector<double>& params) {
  std::vector<double> free_values = objective.FreeValues(params);
  ceres::Problem problem;
  objective.AddResidualBlocks(params, free_values.data(), &problem);
  Evaluation out;
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &out.cost, nullptr, &out.gradient, &crs);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int i = crs.rows[row]; i < crs.rows[row + 1]; ++i) jacobian(row, crs.cols[i]) = crs.values[i];
  }
  out.hessian = jacobian.transpose() * jacobian;
  out.num_residuals = problem.NumResiduals();
  return out;
}

void ExpectEquivalent(const std::string& model_name, const TireData& data, Derivatives derivatives,
                      const std::vector<double>& params, const std::vector<bool>& free = {}) {
  const Model& model = *FindModel(model_name);
  const std::unique_ptr<Objective> plain = MakeObjective(model, data, Options(derivatives, false, free));
  const std::unique_ptr<Objective> packed = MakeObjective(model, data, Options(derivatives, true, free));
  ASSERT_TRUE(plain && packed);
  const Evaluation full = Evaluate(*plain, params);
  const Evaluation compressed = Evaluate(*packed, params);
  EXPECT_EQ(full.num_residuals, data.num_rows());
  EXPECT_LT(compressed.num_residuals, full.num_residuals);
  EXPECT_NEAR(compressed.cost, full.cost, 1e-12 * full.cost);
  ASSERT_EQ(compressed.gradient.size(), full.gradient.size());
  ASSERT_EQ(full.gradient.size(), plain->free_parameters().size());
  const double gradient_scale = Eigen::Map<const Eigen::VectorXd>(full.gradient.data(),
                                                                   full.gradient.size()).norm();
  for (size_t i = 0; i < full.gradient.size(); ++i) {
    EXPECT_NEAR(compressed.gradient[i], full.gradient[i], 1e-10 * gradient_scale) << i;
  }
  EXPECT_LE((compressed.hessian - full.hessian).norm(), 1e-12 * full.hessian.norm());
}

std::vector<double> PerturbedFerrari() {
  std::vector<double> b(Pacejka89Fx::kFerrari.begin(), Pacejka89Fx::kFerrari.end());
  b[0] = 1.5;
  b[4] = 200.0;
  return b;
}

TEST(CompressedBlockCost, SameCostGradientAndHessianAsTheFullBlocks) {
  const TireData beckman = testing::BeckmanData();
  ExpectEquivalent("magic-trick", beckman, Derivatives::kAnalytic, {9.625, 31.0, 2.375});
  ExpectEquivalent("magic-trick", beckman, Derivatives::kAutomatic, {7.0, 25.0, 1.7});
  const TireData pac89 = testing::BeckmanData("pac89-fx");
  ExpectEquivalent("pac89-fx", pac89, Derivatives::kAutomatic, PerturbedFerrari());
}

TEST(CompressedBlockCost, SameCostGradientAndHessianOnPartialFreeSets) {
  // The parameter block holds the free parameters only: k of them, and
  // k + 1 compressed residuals per block.
  const TireData beckman = testing::BeckmanData();
  ExpectEquivalent("magic-trick", beckman, Derivatives::kAnalytic, {9.625, 31.0, 2.375},
                   {false, true, true});
  ExpectEquivalent("magic-trick", beckman, Derivatives::kAutomatic, {7.0, 25.0, 1.7},
                   {true, false, false});
  const TireData pac89 = testing::BeckmanData("pac89-fx");
  ExpectEquivalent("pac89-fx", pac89, Derivatives::kAutomatic, PerturbedFerrari(),
                   testing::FreeOnly(FindModel("pac89-fx")->info(), {0, 2, 4, 8}));
}

// The residual vector of the problem at `params`, evaluated without any
// Jacobian (as Ceres evaluates a trial step), and its cost.
std::vector<double> ResidualsOnly(const Objective& objective, const std::vector<double>& params,
                                  double* cost) {
  std::vector<double> free_values = objective.FreeValues(params);
  ceres::Problem problem;
  objective.AddResidualBlocks(params, free_values.data(), &problem);
  std::vector<double> residuals;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), cost, &residuals, nullptr, nullptr);
  return residuals;
}

TEST(CompressedBlockCost, WithoutAJacobianTheSameNormPerBlock) {
  // A block of 50 rows evaluated without a Jacobian is (‖r‖, 0, ..., 0)
  // for the auto-diff path, and the kernel's one block of all rows (its
  // normal equations summed in chunks of 50) is (R⁻ᵀ·Jᵀr, √(rᵀr −
  // ‖R⁻ᵀ·Jᵀr‖²)): either way k + 1 numbers of the norm of the block's
  // residuals, so the cost of a trial step is the full one.
  struct Case {
    const char* model;
    Derivatives derivatives;
    std::vector<double> params;
  };
  for (const Case& c : {Case{"magic-trick", Derivatives::kAnalytic, {9.625, 31.0, 2.375}},
                        Case{"magic-trick", Derivatives::kAutomatic, {7.0, 25.0, 1.7}},
                        Case{"pac89-fx", Derivatives::kAutomatic, PerturbedFerrari()}}) {
    SCOPED_TRACE(std::string(c.model) + (c.derivatives == Derivatives::kAnalytic ? " analytic" : " auto"));
    const Model& model = *FindModel(c.model);
    const TireData data = testing::BeckmanData(c.model);
    const std::unique_ptr<Objective> plain = MakeObjective(model, data, Options(c.derivatives, false));
    const std::unique_ptr<Objective> packed = MakeObjective(model, data, Options(c.derivatives, true));
    ASSERT_TRUE(plain && packed);
    double full_cost = 0.0, compressed_cost = 0.0;
    const std::vector<double> full = ResidualsOnly(*plain, c.params, &full_cost);
    const std::vector<double> compressed = ResidualsOnly(*packed, c.params, &compressed_cost);
    const size_t k = plain->free_parameters().size();
    ASSERT_EQ(full.size(), 336u);
    // 336 rows: 6 blocks of 50 compressed to k + 1, and a last of 36; the
    // kernel's one block.
    const size_t blocks = c.derivatives == Derivatives::kAnalytic ? 1 : 7;
    ASSERT_EQ(compressed.size(), blocks * (k + 1));
    EXPECT_NEAR(compressed_cost, full_cost, 1e-12 * full_cost);
    // The residuals themselves are y − F: the formula's own on the auto-diff
    // path, the kernel's SIMD arithmetic (to 1e-12, magic_trick_kernel_test)
    // on the analytic one.
    const std::vector<double> formula = plain->Residuals(c.params);
    ASSERT_EQ(formula.size(), full.size());
    for (size_t i = 0; i < full.size(); ++i) {
      if (c.derivatives == Derivatives::kAutomatic) {
        EXPECT_EQ(full[i], formula[i]) << "row " << i;
      } else {
        EXPECT_NEAR(full[i], formula[i], 1e-12 * std::max(1.0, std::abs(formula[i]))) << "row " << i;
      }
    }
    for (size_t b = 0; b < blocks; ++b) {
      const size_t rows = blocks == 1 ? 336 : b < 6 ? 50 : 36;
      const double block_norm =
          Eigen::Map<const Eigen::VectorXd>(full.data() + 50 * b, static_cast<Eigen::Index>(rows)).norm();
      const double compressed_norm = Eigen::Map<const Eigen::VectorXd>(
          compressed.data() + (k + 1) * b, static_cast<Eigen::Index>(k + 1)).norm();
      EXPECT_NEAR(compressed_norm, block_norm, 1e-12 * block_norm) << "block " << b;
    }
  }
}

TEST(CompressedBlockCost, CostFunctionWithAndWithoutJacobian) {
  // CompressedBlockCost itself, around one auto-diff block of 50 Pac89
  // rows with 4 free parameters: without a Jacobian it returns (‖r‖, 0, 0,
  // 0, 0); with one, c and J_c with ‖c‖ = ‖r‖, J_cᵀc = Jᵀr, J_cᵀJ_c = JᵀJ.
  const TireData data = testing::BeckmanData("pac89-fx");
  const Model& model = *FindModel("pac89-fx");
  ObjectiveOptions options;
  options.free = testing::FreeOnly(model.info(), {0, 2, 4, 8});
  const std::unique_ptr<Objective> objective = MakeObjective(model, data, options);
  ASSERT_NE(objective, nullptr);
  const std::vector<double> params = PerturbedFerrari();
  const ResidualBlockSpec spec = objective->Block(100, 150, params);
  std::unique_ptr<ceres::CostFunction> inner = model.MakeAutoDiffBlock(spec);
  const CompressedBlockCost compressed(model.MakeAutoDiffBlock(spec));
  ASSERT_EQ(compressed.num_residuals(), 5);
  ASSERT_EQ(compressed.parameter_block_sizes(), (std::vector<int32_t>{4}));
  const std::vector<double> free = objective->FreeValues(params);
  const double* parameters[1] = {free.data()};

  Eigen::VectorXd r(50);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(50, 4);
  double* j_blocks[1] = {j.data()};
  ASSERT_TRUE(inner->Evaluate(parameters, r.data(), j_blocks));

  Eigen::VectorXd c(5);
  ASSERT_TRUE(compressed.Evaluate(parameters, c.data(), nullptr));
  EXPECT_DOUBLE_EQ(c[0], r.norm());
  for (int i = 1; i < 5; ++i) EXPECT_EQ(c[i], 0.0) << i;
  double* no_jacobian[1] = {nullptr};  // a block Ceres needs no Jacobian of
  c.setConstant(7.0);
  ASSERT_TRUE(compressed.Evaluate(parameters, c.data(), no_jacobian));
  EXPECT_DOUBLE_EQ(c[0], r.norm());

  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jc(5, 4);
  double* jc_blocks[1] = {jc.data()};
  ASSERT_TRUE(compressed.Evaluate(parameters, c.data(), jc_blocks));
  EXPECT_NEAR(c.norm(), r.norm(), 1e-13 * r.norm());
  const Eigen::VectorXd jtr = j.transpose() * r;
  EXPECT_LE((jc.transpose() * c - jtr).norm(), 1e-12 * jtr.norm());
  const Eigen::MatrixXd jtj = j.transpose() * j;
  EXPECT_LE((jc.transpose() * jc - jtj).norm(), 1e-12 * jtj.norm());
  EXPECT_EQ(jc.row(4).norm(), 0.0);  // [R; 0]
}

// The residuals and Jacobian of `problem` at its current parameter values.
struct Values {
  std::vector<double> residuals;
  std::vector<double> jacobian;
};

Values EvaluateAt(ceres::Problem* problem, bool with_jacobian) {
  Values out;
  double cost = 0.0;
  ceres::CRSMatrix crs;
  problem->Evaluate(ceres::Problem::EvaluateOptions(), &cost, &out.residuals, nullptr,
                    with_jacobian ? &crs : nullptr);
  out.jacobian = crs.values;
  return out;
}

TEST(CompressedBlockCost, KernelBlocksReuseTheirSumsOnlyAtTheSameParameters) {
  // The kernel's normal-equation blocks keep the sums of their last
  // evaluation for a Jacobian asked at the same parameters (Ceres' trial
  // step, then the step taken). Whatever came before, an evaluation must
  // be bit for bit that of a fresh problem at the same point.
  const Model& model = *FindModel("magic-trick");
  const TireData data = testing::BeckmanData();
  const std::unique_ptr<Objective> objective =
      MakeObjective(model, data, Options(Derivatives::kAnalytic, true));
  ASSERT_NE(objective, nullptr);
  const std::vector<double> p1 = {9.625, 31.0, 2.375};
  const std::vector<double> p2 = {9.5, 30.6, 2.39};
  auto fresh = [&](const std::vector<double>& params, bool with_jacobian) {
    std::vector<double> free_values = objective->FreeValues(params);
    ceres::Problem problem;
    objective->AddResidualBlocks(params, free_values.data(), &problem);
    return EvaluateAt(&problem, with_jacobian);
  };
  std::vector<double> free_values = objective->FreeValues(p1);
  ceres::Problem problem;
  objective->AddResidualBlocks(p1, free_values.data(), &problem);
  const Values at_p1 = EvaluateAt(&problem, false);  // sums of p1 kept
  EXPECT_EQ(at_p1.residuals, fresh(p1, false).residuals);
  const std::vector<double> p2_free = objective->FreeValues(p2);
  std::copy(p2_free.begin(), p2_free.end(), free_values.begin());  // the block's own storage
  const Values moved = EvaluateAt(&problem, true);  // must not reuse p1's
  const Values expected = fresh(p2, true);
  EXPECT_EQ(moved.residuals, expected.residuals);
  EXPECT_EQ(moved.jacobian, expected.jacobian);
  EXPECT_NE(moved.residuals, at_p1.residuals);
  const Values again = EvaluateAt(&problem, true);  // p2's kept sums
  EXPECT_EQ(again.residuals, expected.residuals);
  EXPECT_EQ(again.jacobian, expected.jacobian);
}

TEST(CompressedBlockCost, ShortBlocksStayUncompressed) {
  // Auto-diff: 336 rows in blocks of 50 leave a last block of 36; with
  // blocks of 4 rows (not more than k + 1 = 4 residuals) nothing is
  // compressed.
  const Model& model = *FindModel("magic-trick");
  const TireData data = testing::BeckmanData();
  const std::vector<double> params = {9.625, 31.0, 2.375};
  ObjectiveOptions options;
  options.residuals.derivatives = Derivatives::kAutomatic;
  options.residuals.rows_per_block = 4;
  const std::unique_ptr<Objective> small = MakeObjective(model, data, options);
  options.residuals.rows_per_block = 50;
  const std::unique_ptr<Objective> large = MakeObjective(model, data, options);
  ASSERT_TRUE(small && large);
  std::vector<double> free_small = small->FreeValues(params);
  ceres::Problem problem;
  small->AddResidualBlocks(params, free_small.data(), &problem);
  EXPECT_EQ(problem.NumResiduals(), 336);
  EXPECT_EQ(problem.NumResidualBlocks(), 84);
  std::vector<double> free_large = large->FreeValues(params);
  ceres::Problem compressed;
  large->AddResidualBlocks(params, free_large.data(), &compressed);
  EXPECT_EQ(compressed.NumResiduals(), 7 * 4);
}

TEST(CompressedBlockCost, KernelRowsAreOneBlockSummedInChunksInRowOrder) {
  // The kernel compresses all rows into one block of k + 1 residuals,
  // whatever rows_per_block (the chunk of its sums), and its sums do not
  // depend on the threads: chunks of 4 rows (84 of them) summed on 1 or 2
  // threads give the same bits. Rows no more than k + 1 stay uncompressed.
  const Model& model = *FindModel("magic-trick");
  const TireData data = testing::BeckmanData();
  const std::vector<double> params = {9.6, 30.8, 2.38};
  ObjectiveOptions options;
  options.residuals.rows_per_block = 4;
  const std::unique_ptr<Objective> chunked = MakeObjective(model, data, options);
  ASSERT_NE(chunked, nullptr);
  std::vector<std::vector<double>> residuals;
  std::vector<std::vector<double>> jacobians;
  for (int threads : {1, 2}) {
    std::vector<double> free_values = chunked->FreeValues(params);
    ceres::Problem problem;
    BlockOptions blocks;
    blocks.num_threads = threads;
    chunked->AddResidualBlocks(params, free_values.data(), &problem, blocks);
    EXPECT_EQ(problem.NumResidualBlocks(), 1);
    EXPECT_EQ(problem.NumResiduals(), 4);
    const Values values = EvaluateAt(&problem, true);
    residuals.push_back(values.residuals);
    jacobians.push_back(values.jacobian);
  }
  EXPECT_EQ(residuals[0], residuals[1]);
  EXPECT_EQ(jacobians[0], jacobians[1]);

  const TireData four = testing::HandMadeData({{0.05, 0.1, 0.15, 0.2}, {3000, 3000, 4000, 4000}},
                                              {{900, 1500, 2300, 2600}});
  const std::unique_ptr<Objective> tiny = MakeObjective(model, four);
  ASSERT_NE(tiny, nullptr);
  std::vector<double> free_values = tiny->FreeValues(params);
  ceres::Problem problem;
  tiny->AddResidualBlocks(params, free_values.data(), &problem);
  EXPECT_EQ(problem.NumResiduals(), 4);
  double cost = 0.0;
  std::vector<double> r;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &r, nullptr, nullptr);
  const std::vector<double> rows = tiny->Residuals(params);
  ASSERT_EQ(r.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(r[i], rows[i], 1e-12 * std::abs(rows[i]));
}

}  // namespace
}  // namespace tirefit
