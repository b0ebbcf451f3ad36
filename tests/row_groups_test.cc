// Binning rows by load, camber and pressure (tirefit/data/row_groups.h):
// the 1-D clustering, the bins it makes of jittered rig loads, the
// --bin-tolerance parser, small bins and sweeps. Expected values are worked
// out by hand in the comments; the Beckman grid's 16 exact groups are held
// in tire_data_test.cc and objective_test.cc.

#include "tirefit/data/row_groups.h"

#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_data.h"

namespace tirefit {
namespace {

using ::testing::HasSubstr;

// A model with the three condition inputs after a slip input.
ModelInfo ConditionModel() {
  ModelInfo info;
  info.name = "conditions";
  for (const char* name : {"alpha", "fz", "gamma", "p"}) {
    VariableInfo input;
    input.name = name;
    info.inputs.push_back(input);
  }
  return info;
}

TireData Conditions(std::vector<double> alpha, std::vector<double> fz, std::vector<double> gamma,
                    std::vector<double> p) {
  return testing::HandMadeData({std::move(alpha), std::move(fz), std::move(gamma), std::move(p)},
                               {});
}

// ------------------------------------------------------------ ClusterLevels

TEST(ClusterLevelsTest, SplitsAtGapsAboveTheToleranceAndTakesMedians) {
  // Sorted: 1, 1.5 | 10, 10.1, 10.2 | 30 with tolerance 1: the gaps 8.5 and
  // 19.8 split, 0.5 and 0.1 do not. Medians: (1 + 1.5)/2, 10.1, 30.
  std::vector<int32_t> level;
  const std::vector<double> levels = ClusterLevels({10.2, 1.0, 30.0, 10.0, 1.5, 10.1}, 1.0, &level);
  EXPECT_EQ(levels, (std::vector<double>{1.25, 10.1, 30.0}));
  EXPECT_EQ(level, (std::vector<int32_t>{1, 0, 2, 1, 0, 1}));
}

TEST(ClusterLevelsTest, ZeroToleranceIsExactEquality) {
  std::vector<int32_t> level;
  const std::vector<double> levels = ClusterLevels({2.0, 1.0, 2.0, 1.0 + 1e-12}, 0.0, &level);
  EXPECT_EQ(levels, (std::vector<double>{1.0, 1.0 + 1e-12, 2.0}));
  EXPECT_EQ(level, (std::vector<int32_t>{2, 0, 2, 1}));
}

TEST(ClusterLevelsTest, RepeatedValuesCountInTheMedian) {
  // Sorted 1, 1, 1, 2 | 10, 10 with tolerance 1.5: four values, the median
  // the mean of the second and third, (1 + 1)/2; then 10. Few distinct
  // values (found by scanning) and the same rows among 40 more distinct
  // ones far away (found by sorting) give the same clusters.
  const std::vector<double> few = {10.0, 1.0, 2.0, 1.0, 10.0, 1.0};
  std::vector<int32_t> level;
  EXPECT_EQ(ClusterLevels(few, 1.5, &level), (std::vector<double>{1.0, 10.0}));
  EXPECT_EQ(level, (std::vector<int32_t>{1, 0, 0, 0, 1, 0}));
  std::vector<double> many = few;
  for (int i = 0; i < 40; ++i) many.push_back(1000.0 + 10.0 * i);  // 40 levels of one row
  const std::vector<double> levels = ClusterLevels(many, 1.5, &level);
  ASSERT_EQ(levels.size(), 42u);
  EXPECT_EQ(levels[0], 1.0);
  EXPECT_EQ(levels[1], 10.0);
  EXPECT_EQ(levels[41], 1390.0);
  EXPECT_EQ(std::vector<int32_t>(level.begin(), level.begin() + 6),
            (std::vector<int32_t>{1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(level.back(), 41);
}

TEST(ClusterLevelsTest, ManyDistinctValuesClusterAsTheyAreSorted) {
  // 60 distinct values (sorted, not scanned): 999.85 .. 1000.14 and
  // 1999.85 .. 2000.14 in steps of 0.01 with tolerance 0.05, interleaved.
  // Each cluster has 30 values, its median the mean of its 15th and 16th.
  std::vector<double> values;
  for (int i = 0; i < 30; ++i) {
    values.push_back(1000.0 + 0.01 * (i - 15));
    values.push_back(2000.0 + 0.01 * (i - 15));
  }
  std::vector<int32_t> level;
  const std::vector<double> levels = ClusterLevels(values, 0.05, &level);
  EXPECT_EQ(levels, (std::vector<double>{0.5 * (values[28] + values[30]),
                                         0.5 * (values[29] + values[31])}));
  for (size_t r = 0; r < values.size(); ++r) EXPECT_EQ(level[r], static_cast<int32_t>(r % 2));
}

TEST(ClusterLevelsTest, ChainedSmallGapsMakeOneClusterWiderThanTheTolerance) {
  // Gaps of 0.8 < 1 chain 0 .. 2.4 into one cluster; its median is the mean
  // of the middle two, (0.8 + 1.6)/2 = 1.2.
  std::vector<int32_t> level;
  const std::vector<double> levels = ClusterLevels({0.0, 0.8, 1.6, 2.4}, 1.0, &level);
  EXPECT_EQ(levels, (std::vector<double>{0.5 * (0.8 + 1.6)}));
  EXPECT_EQ(level, (std::vector<int32_t>{0, 0, 0, 0}));
}

TEST(ClusterLevelsTest, AnOutlierDoesNotMoveItsClustersLevel) {
  // 100, 100, 100, 104 within 10 of each other: the median is 100 where a
  // mean would be 101; 500 is a level of its own.
  std::vector<int32_t> level;
  EXPECT_EQ(ClusterLevels({100.0, 104.0, 100.0, 500.0, 100.0}, 10.0, &level),
            (std::vector<double>{100.0, 500.0}));
  EXPECT_TRUE(ClusterLevels({}, 1.0, &level).empty());
  EXPECT_TRUE(level.empty());
}

// ---------------------------------------------------------------- GroupRows

// Loads 2000, 4000, 6000 N with a jitter of up to ±30 N, cambers 0 and
// 0.035 rad (2°) with ±0.001 rad, pressure 2e5 Pa with ±500 Pa: a rig's
// set points. Row r: load (r / 2) % 3, camber r % 2.
TireData JitteredConditions(int rows) {
  std::vector<double> alpha, fz, gamma, p;
  for (int r = 0; r < rows; ++r) {
    const double jitter = static_cast<double>(r % 7 - 3) / 3.0;  // -1 .. 1
    alpha.push_back(0.001 * r);
    fz.push_back(2000.0 * (1 + (r / 2) % 3) + 30.0 * jitter);
    gamma.push_back(0.035 * (r % 2) + 0.001 * jitter);
    p.push_back(2e5 + 500.0 * jitter);
  }
  return Conditions(alpha, fz, gamma, p);
}

TEST(GroupRowsTest, JitteredRigLoadsAndCambersGiveOneBinPerSetPoint) {
  const TireData data = JitteredConditions(420);
  const RowGroups groups = GroupRows(data, ConditionModel());
  // Pressure jitters within 5 kPa: one level, no key.
  EXPECT_EQ(groups.key_names, (std::vector<std::string>{"fz", "gamma"}));
  // 3 loads x 2 cambers, in order of first appearance: rows 0, 1 are load
  // 2000 at cambers 0 and 0.035, rows 2, 3 load 4000, ...
  ASSERT_EQ(groups.count(), 6);
  const double nominal_fz[] = {2000, 2000, 4000, 4000, 6000, 6000};
  const double nominal_gamma[] = {0, 0.035, 0, 0.035, 0, 0.035};
  for (int32_t g = 0; g < 6; ++g) {
    // Bin k holds rows k + 6m, m = 0..69, whose jitter (k + 6m) % 7 takes
    // each of its 7 values 10 times: the middle two of the 70 sorted are
    // both jitter 0, so the median is the set point exactly.
    EXPECT_EQ(groups.keys[g][0], nominal_fz[g]) << g;
    EXPECT_EQ(groups.keys[g][1], nominal_gamma[g]) << g;
    EXPECT_EQ(groups.rows[g], 70) << g;  // 420 rows / 6
  }
  for (size_t r = 0; r < 420; ++r) {
    EXPECT_EQ(groups.group[r], static_cast<int32_t>(((r / 2) % 3) * 2 + r % 2)) << r;
  }
  // By exact equality (every tolerance 0) every distinct load is a bin:
  // the 7 jitters x 3 loads x 2 cambers that occur.
  const BinOptions exact{0.0, 0.0, 0.0, 10};
  EXPECT_EQ(GroupRows(data, ConditionModel(), exact).count(), 42);
}

TEST(GroupRowsTest, AToleranceAboveTheGapsMergesTheLevels) {
  BinOptions options;
  options.fz = 2500.0;  // the load gaps are about 2000 - 60 N
  const RowGroups groups = GroupRows(JitteredConditions(60), ConditionModel(), options);
  EXPECT_EQ(groups.key_names, (std::vector<std::string>{"gamma"}));
  EXPECT_EQ(groups.count(), 2);
}

// ------------------------------------------------------- ParseBinTolerances

TEST(ParseBinTolerancesTest, SetsTheNamedTolerancesAndKeepsTheOthers) {
  BinOptions options;
  ASSERT_TRUE(ParseBinTolerances("fz:150,p:2500", &options).ok());
  EXPECT_EQ(options.fz, 150.0);
  EXPECT_EQ(options.gamma, BinOptions().gamma);
  EXPECT_EQ(options.p, 2500.0);
  ASSERT_TRUE(ParseBinTolerances("gamma:0", &options).ok());
  EXPECT_EQ(options.gamma, 0.0);
  EXPECT_EQ(options.fz, 150.0);
}

TEST(ParseBinTolerancesTest, RefusesBadItemsNamingTheFlag) {
  for (const char* spec : {"fz", "load:100", "fz:-1", "fz:nan", "fz:inf", "fz:1,gamma:x"}) {
    BinOptions options;
    const Status status = ParseBinTolerances(spec, &options);
    EXPECT_FALSE(status.ok()) << spec;
    EXPECT_THAT(status.message(), HasSubstr("--bin-tolerance")) << spec;
    EXPECT_EQ(options.fz, BinOptions().fz) << spec;  // unchanged on error
  }
}

TEST(BinOptionsTest, IsValidRefusesNegativeOrNonFiniteTolerances) {
  std::string error;
  EXPECT_TRUE(BinOptions().IsValid(&error));
  BinOptions options;
  options.p = -1.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("p"));
  options = BinOptions();
  options.gamma = std::nan("");
  EXPECT_FALSE(options.IsValid(&error));
  options = BinOptions();
  options.min_rows = 0;
  EXPECT_FALSE(options.IsValid(&error));
}

// ------------------------------------------- SmallGroups, GroupName, sweeps

TEST(SmallGroupsTest, ListsTheGroupsBelowTheMinimumAndNamesThem) {
  // Loads 1000 (4 rows), 3000 (1 row: a load ramp between sweeps), 5000
  // (3 rows).
  const TireData data = Conditions({0, 1, 2, 3, 0, 0, 1, 2}, {1000, 1000, 1000, 1000, 3000, 5000, 5000, 5000},
                                   {0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0, 0});
  const RowGroups groups = GroupRows(data, ConditionModel());
  ASSERT_EQ(groups.count(), 3);
  EXPECT_EQ(groups.rows, (std::vector<int64_t>{4, 1, 3}));
  EXPECT_EQ(SmallGroups(groups, 3), (std::vector<int32_t>{1}));
  EXPECT_EQ(SmallGroups(groups, 4), (std::vector<int32_t>{1, 2}));
  EXPECT_EQ(GroupName(groups, 1), "fz=3000");
  RowGroups none;
  none.keys = {{}};
  EXPECT_EQ(GroupName(none, 0), "all rows");
}

TEST(CountSweepsTest, CountsRunsOfABinOverWhichTheSlipVaries) {
  // Bins in time: A A A | B B | A A | B | A A. Slip varies in the first A
  // run, the B run and the second A run; the lone B row and the last A run
  // (slip 7, 7) are no sweeps. A: 2 sweeps, B: 1.
  RowGroups groups;
  groups.keys = {{1.0}, {2.0}};
  groups.group = {0, 0, 0, 1, 1, 0, 0, 1, 0, 0};
  const std::vector<double> slip = {0, 1, 2, 0, 1, 3, 4, 5, 7, 7};
  EXPECT_EQ(CountSweeps(groups, slip), (std::vector<int32_t>{2, 1}));
}

}  // namespace
}  // namespace tirefit
