#ifndef TIREFIT_TESTS_TEST_DATA_H_
#define TIREFIT_TESTS_TEST_DATA_H_

#include <string>

#include <gtest/gtest.h>

#include "tirefit/tirefit.h"

namespace tirefit::testing {

/// The bundled Beckman dataset (Genta's Ferrari Pac89 curve on Beckman's
/// 21 x 16 grid), laid out for `model_name`.
inline FitData BeckmanData(const std::string& model_name = "magic-trick") {
  Dataset dataset;
  const Status status = ReadCsv(std::string(TIREFIT_DATASETS_DIR) + "/beckman-ferrari-fx.csv",
                                &dataset);
  EXPECT_TRUE(status.ok()) << status.message();
  FitData data;
  const Status made = MakeFitData(dataset, FindModel(model_name)->info(), {}, &data);
  EXPECT_TRUE(made.ok()) << made.message();
  return data;
}

/// Data synthesised from `model_name` at `params` over `ranges` (one per
/// input), with optional noise.
inline FitData SyntheticData(const std::string& model_name, const std::vector<double>& params,
                             const std::vector<Range>& ranges, double noise = 0.0,
                             uint64_t seed = 1) {
  const Model& model = *FindModel(model_name);
  SynthOptions options;
  options.parameters = params;
  options.inputs = ranges;
  options.noise = noise;
  options.seed = seed;
  Dataset dataset;
  const Status status = Synthesize(model, options, &dataset);
  EXPECT_TRUE(status.ok()) << status.message();
  FitData data;
  const Status made = MakeFitData(dataset, model.info(), {}, &data);
  EXPECT_TRUE(made.ok()) << made.message();
  return data;
}

/// Beckman's grid: A = 9.5..9.75, B = 30.5..31.5, P = 2.25..2.5, step 1/8.
inline GridSearchOptions BeckmanGrid() {
  GridSearchOptions options;
  options.axes = {{0, {9.5, 9.75, 0.125}}, {1, {30.5, 31.5, 0.125}}, {2, {2.25, 2.5, 0.125}}};
  return options;
}

}  // namespace tirefit::testing

#endif  // TIREFIT_TESTS_TEST_DATA_H_
