// The Objective (tirefit/solve/objective.h): which channels it fits and
// with which scales, the free set, the checks of Objective::Create, χ² and
// the residuals, and the Ceres problem it builds on the free parameters.
//
// Expected channels and messages follow objective.cc's rules: without
// --channels, the channels the free parameters act on (ParameterInfo::
// channel; "" = every measured channel); scales 1 for one channel and
// 1/max|y| per channel for several. The two-channel cases use the test model
// of test_models.h; expected gradients are central differences of
// Objective::ChiSquare (Ceres' cost is ½χ²).

#include "tirefit/solve/objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ceres/problem.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_data.h"
#include "test_models.h"
#include "tirefit/data/synth.h"
#include "tirefit/models/magic_formula_file.h"

namespace tirefit {
namespace {

using ::testing::HasSubstr;
using testing::CreateStatus;
using testing::FreeOnly;
using testing::MakeObjective;
using testing::TwoChannelModel;
using testing::TwoChannelTrick;

const Model& MagicTrickModel() { return *FindModel("magic-trick"); }

// The two-channel model's data: a full grid of κ, α and Fz, γ = 0, with
// the columns `columns` of kappa, alpha, fz, gamma, fx, fy.
TireData TwoChannelData(const std::vector<std::string>& columns,
                        const std::vector<double>& params = {10.0, 30.0, 2.5, 8.0, 20.0, 2.0, 0.5,
                                                             3.0},
                        Range alpha = {-0.2, 0.2, 0.05}) {
  SynthOptions synth;
  synth.parameters = params;
  synth.inputs = {{-0.2, 0.2, 0.05}, alpha, {2000.0, 6000.0, 2000.0}, {0.0, 0.0, 1.0}};
  Dataset all;
  EXPECT_TRUE(Synthesize(TwoChannelModel(), synth, &all).ok());
  Dataset dataset("rig.csv");
  for (const std::string& column : columns) {
    EXPECT_TRUE(dataset.AddColumn(column, all.column(all.FindColumn(column))).ok());
  }
  TireData data;
  const Status status = MakeTireData(dataset, TwoChannelModel().info(), {}, &data);
  EXPECT_TRUE(status.ok()) << status.message();
  return data;
}

const std::vector<std::string> kBothChannels = {"kappa", "alpha", "fz", "fx", "fy"};
const std::vector<std::string> kOnlyFx = {"kappa", "alpha", "fz", "fx"};

// The channels an objective with `options` fits.
std::vector<int> ChannelsOf(const TireData& data, const ObjectiveOptions& options) {
  const std::unique_ptr<Objective> objective = MakeObjective(TwoChannelModel(), data, options);
  return objective == nullptr ? std::vector<int>{-1} : objective->channels();
}

ObjectiveOptions Freeing(std::initializer_list<int> free) {
  ObjectiveOptions options;
  options.free = FreeOnly(TwoChannelTrick::Info(), free);
  return options;
}

// ------------------------------------------------------------------ channels

TEST(ObjectiveChannels, DefaultIsTheChannelsOfTheFreeParameters) {
  using M = TwoChannelTrick;
  const TireData data = TwoChannelData(kBothChannels);
  EXPECT_EQ(ChannelsOf(data, Freeing({M::kAx, M::kBx, M::kPx})), (std::vector<int>{M::kFx}));
  EXPECT_EQ(ChannelsOf(data, Freeing({M::kBy, M::kG})), (std::vector<int>{M::kFy}));
  EXPECT_EQ(ChannelsOf(data, Freeing({M::kPy, M::kAx})), (std::vector<int>{M::kFx, M::kFy}));
  // L acts on every channel (channel ""): every channel the data measure.
  EXPECT_EQ(ChannelsOf(data, Freeing({M::kL})), (std::vector<int>{M::kFx, M::kFy}));
  EXPECT_EQ(ChannelsOf(data, ObjectiveOptions()), (std::vector<int>{M::kFx, M::kFy}));
  // Nothing free (a grid search's objective): the measured channels.
  EXPECT_EQ(ChannelsOf(data, Freeing({})), (std::vector<int>{M::kFx, M::kFy}));

  const TireData only_fx = TwoChannelData(kOnlyFx);
  EXPECT_EQ(ChannelsOf(only_fx, Freeing({M::kL})), (std::vector<int>{M::kFx}));
  EXPECT_EQ(ChannelsOf(only_fx, Freeing({M::kBx, M::kL})), (std::vector<int>{M::kFx}));
  EXPECT_EQ(ChannelsOf(only_fx, Freeing({})), (std::vector<int>{M::kFx}));
  // The Magic Trick's parameters act on y.
  const TireData beckman = testing::BeckmanData();
  const std::unique_ptr<Objective> magic = MakeObjective(MagicTrickModel(), beckman);
  ASSERT_NE(magic, nullptr);
  EXPECT_EQ(magic->channels(), (std::vector<int>{0}));
  EXPECT_EQ(magic->scales(), (std::vector<double>{1.0}));
}

TEST(ObjectiveChannels, AFreeParametersChannelMustBeMeasured) {
  const TireData only_fx = TwoChannelData(kOnlyFx);
  const Status status =
      CreateStatus(TwoChannelModel(), only_fx, Freeing({TwoChannelTrick::kBx, TwoChannelTrick::kBy}));
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(),
            "rig.csv: no column for channel 'fy', which the free parameters act on (default "
            "column 'fy'; columns: kappa, alpha, fz, fx; map one with --columns=fy:COLUMN)");
  // Data that measure none of the channels, nothing free.
  const TireData none = TwoChannelData({"kappa", "alpha", "fz"});
  const Status nothing = CreateStatus(TwoChannelModel(), none, Freeing({}));
  EXPECT_EQ(nothing.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(nothing.message(),
            "rig.csv: measures none of the channels of two-channel-trick (fx, fy)");
}

TEST(ObjectiveChannels, ExplicitChannelsInTheOrderGiven) {
  const TireData data = TwoChannelData(kBothChannels);
  ObjectiveOptions options = Freeing({TwoChannelTrick::kBx});
  options.channels = {"fy", "fx"};  // fy although only a parameter of fx is free
  EXPECT_EQ(ChannelsOf(data, options), (std::vector<int>{1, 0}));
  options.channels = {"fy"};
  EXPECT_EQ(ChannelsOf(data, options), (std::vector<int>{1}));
  const TireData beckman = testing::BeckmanData();
  ObjectiveOptions y;
  y.channels = {"y"};
  const std::unique_ptr<Objective> magic = MakeObjective(MagicTrickModel(), beckman, y);
  ASSERT_NE(magic, nullptr);
  EXPECT_EQ(magic->channels(), (std::vector<int>{0}));
}

TEST(ObjectiveChannels, UnknownRepeatedOrUnmeasuredChannelIsRefused) {
  const TireData beckman = testing::BeckmanData();
  ObjectiveOptions options;
  options.channels = {"fx"};
  Status status = CreateStatus(MagicTrickModel(), beckman, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "--channels: model magic-trick has no channel 'fx' (channels: y)");

  const TireData only_fx = TwoChannelData(kOnlyFx);
  options.channels = {"fx", "mz"};
  status = CreateStatus(TwoChannelModel(), only_fx, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(),
            "--channels: model two-channel-trick has no channel 'mz' (channels: fx, fy)");
  options.channels = {"fx", "fx"};
  status = CreateStatus(TwoChannelModel(), only_fx, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "--channels: channel 'fx' given twice");
  options.channels = {"fx", "fy"};
  status = CreateStatus(TwoChannelModel(), only_fx, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(),
            "rig.csv: no column for channel 'fy' (default column 'fy'; columns: kappa, alpha, fz, "
            "fx; map one with --columns=fy:COLUMN)");
}

// -------------------------------------------------------------------- scales

TEST(ObjectiveScales, OneForOneChannelAndOneOverThePeakForSeveral) {
  const TireData data = TwoChannelData(kBothChannels);
  const std::unique_ptr<Objective> both = MakeObjective(TwoChannelModel(), data);
  ASSERT_NE(both, nullptr);
  ASSERT_EQ(both->scales().size(), 2u);
  for (int c = 0; c < 2; ++c) {
    double peak = 0.0;
    for (double y : data.channels[static_cast<size_t>(c)]) peak = std::max(peak, std::abs(y));
    ASSERT_GT(peak, 0.0);
    EXPECT_EQ(both->scales()[static_cast<size_t>(c)], 1.0 / peak) << c;
  }
  const std::unique_ptr<Objective> one =
      MakeObjective(TwoChannelModel(), data, Freeing({TwoChannelTrick::kBy}));
  ASSERT_NE(one, nullptr);
  EXPECT_EQ(one->scales(), (std::vector<double>{1.0}));
  // A channel that is 0 on every row keeps the scale 1.
  const TireData zero_fy =
      TwoChannelData(kBothChannels, {10.0, 30.0, 2.5, 8.0, 0.0, 2.0, 0.0, 0.0});
  const std::unique_ptr<Objective> flat = MakeObjective(TwoChannelModel(), zero_fy);
  ASSERT_NE(flat, nullptr);
  EXPECT_EQ(flat->scales()[1], 1.0);
}

TEST(ObjectiveScales, ExplicitScalesWeighTheResiduals) {
  const TireData beckman = testing::BeckmanData();
  const std::unique_ptr<Objective> plain = MakeObjective(MagicTrickModel(), beckman);
  ObjectiveOptions options;
  options.channel_scales = {0.5};
  const std::unique_ptr<Objective> halved = MakeObjective(MagicTrickModel(), beckman, options);
  ASSERT_TRUE(plain && halved);
  EXPECT_EQ(halved->scales(), (std::vector<double>{0.5}));
  const double params[3] = {9.625, 31.0, 2.375};
  // (0.5·r)² = 0.25·r² exactly in binary floating point, term by term.
  EXPECT_EQ(halved->ChiSquare(params), 0.25 * plain->ChiSquare(params));
  const std::vector<double> r = plain->Residuals({9.625, 31.0, 2.375});
  const std::vector<double> r_half = halved->Residuals({9.625, 31.0, 2.375});
  for (size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r_half[i], 0.5 * r[i]) << i;
  // Two explicit scales for the two channels, in the order of the channels.
  const TireData data = TwoChannelData(kBothChannels);
  ObjectiveOptions two;
  two.channels = {"fy", "fx"};
  two.channel_scales = {2.0, 0.25};
  const std::unique_ptr<Objective> weighed = MakeObjective(TwoChannelModel(), data, two);
  ASSERT_NE(weighed, nullptr);
  EXPECT_EQ(weighed->scales(), (std::vector<double>{2.0, 0.25}));
}

TEST(ObjectiveScales, WrongCountOrNonPositiveScalesAreRefused) {
  const TireData beckman = testing::BeckmanData();
  ObjectiveOptions options;
  options.channel_scales = {1.0, 2.0};
  Status status = CreateStatus(MagicTrickModel(), beckman, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "objective: 2 channel scales for 1 channels");
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    options.channel_scales = {bad};
    status = CreateStatus(MagicTrickModel(), beckman, options);
    EXPECT_EQ(status.code(), StatusCode::kInvalidInput) << bad;
    EXPECT_EQ(status.message(), "objective: a channel scale must be finite and > 0") << bad;
  }
}

// ------------------------------------------------------------ checks of Create

TEST(ObjectiveCreate, FreeMaskMustFlagEveryParameter) {
  const TireData beckman = testing::BeckmanData();
  ObjectiveOptions options;
  options.free = {true, false};
  const Status status = CreateStatus(MagicTrickModel(), beckman, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "objective: free must flag all 3 parameters of magic-trick");
  // Empty: every parameter free.
  const std::unique_ptr<Objective> all = MakeObjective(MagicTrickModel(), beckman);
  ASSERT_NE(all, nullptr);
  EXPECT_EQ(all->free_parameters(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(all->options().free, (std::vector<bool>{true, true, true}));
  options.free = {false, true, false};
  const std::unique_ptr<Objective> only_b = MakeObjective(MagicTrickModel(), beckman, options);
  ASSERT_NE(only_b, nullptr);
  EXPECT_EQ(only_b->free_parameters(), (std::vector<int>{1}));
  EXPECT_TRUE(only_b->is_free(1));
  EXPECT_FALSE(only_b->is_free(0));
}

TEST(ObjectiveCreate, FreesOnlyWhatTheModelUses) {
  // An MF 6.1 model's schema holds MF 5.2's LGAX..LGAZ and PHY3 too: an
  // empty free mask frees what 6.1 uses, and a mask that frees LGAY is
  // refused.
  MagicFormulaFile file;
  ASSERT_TRUE(ReadMagicFormulaFile(std::string(TIREFIT_TEST_DATA_DIR) + "/tir/MagicFormula61_Paramerters.tir",
                                   &file).ok());
  const ModelInfo& info = file.model->info();
  SynthOptions synth;
  synth.parameters = file.values;
  synth.inputs = {{3000.0, 5000.0, 2000.0}, {-0.1, 0.1, 0.05}, {-0.1, 0.1, 0.05}, {0.0, 0.05, 0.05},
                  {20.0, 20.0, 1.0}, {2e5, 3e5, 1e5}};
  Dataset dataset;
  ASSERT_TRUE(Synthesize(*file.model, synth, &dataset).ok());
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, info, {}, &data).ok());
  ObjectiveOptions options;
  options.channels = {"fy"};
  const std::unique_ptr<Objective> objective = MakeObjective(*file.model, data, options);
  ASSERT_NE(objective, nullptr);
  const int lgay = info.FindParameter("LGAY");
  EXPECT_FALSE(objective->is_free(lgay));
  const std::vector<bool> used = info.UsedParameters();
  EXPECT_EQ(static_cast<int>(objective->free_parameters().size()),
            static_cast<int>(std::count(used.begin(), used.end(), true)));
  options.free = used;
  options.free[static_cast<size_t>(lgay)] = true;
  const Status status = CreateStatus(*file.model, data, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "objective: LGAY is not a parameter of mf-6.1 (MF 5.2 only) and cannot be free");
}

TEST(ObjectiveCreate, EveryRowTheSameSlipIsRefused) {
  const TireData same_x = testing::HandMadeData({{0.05, 0.05, 0.05}, {1000.0, 2000.0, 3000.0}},
                                                {{1.0, 2.0, 3.0}}, "rig.csv");
  const Status status = CreateStatus(MagicTrickModel(), same_x);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(),
            "rig.csv: every row has the same x = 0.05: the slip dependence of y cannot be "
            "identified");
  // Each fitted channel's own slip input must vary: with one α, fy cannot
  // be fitted, fx can.
  const TireData one_alpha = TwoChannelData(kBothChannels, {10.0, 30.0, 2.5, 8.0, 20.0, 2.0, 0.5, 3.0},
                                            {0.1, 0.1, 1.0});
  EXPECT_TRUE(CreateStatus(TwoChannelModel(), one_alpha, Freeing({TwoChannelTrick::kBx})).ok());
  const Status fy = CreateStatus(TwoChannelModel(), one_alpha, Freeing({TwoChannelTrick::kBy}));
  EXPECT_EQ(fy.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(fy.message(),
            "rig.csv: every row has the same alpha = 0.1: the slip dependence of fy cannot be "
            "identified");
}

TEST(ObjectiveCreate, RefusesEmptyOrForeignDataAndEmptyBlocks) {
  const TireData empty = testing::HandMadeData({{}, {}}, {{}}, "none.csv");
  Status status = CreateStatus(MagicTrickModel(), empty);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "none.csv: no data rows");
  // Data laid out for the unscaled model (one input) given to the scaled one.
  const TireData unscaled = testing::HandMadeData({{0.1, 0.2}}, {{1.0, 2.0}}, "x.csv");
  status = CreateStatus(MagicTrickModel(), unscaled);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "x.csv: data laid out for another model than magic-trick");
  const TireData beckman = testing::BeckmanData();
  ObjectiveOptions options;
  options.residuals.rows_per_block = 0;
  status = CreateStatus(MagicTrickModel(), beckman, options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "objective: rows_per_block must be > 0");
}

// -------------------------------------------------------- χ² and residuals

// Σ r² of Residuals(), in their (row-major) order.
double SumOfSquares(const std::vector<double>& residuals) {
  double sum = 0.0;
  for (double r : residuals) sum += r * r;
  return sum;
}

TEST(ObjectiveValues, ResidualsSquaredSumToChiSquareBitForBit) {
  const TireData beckman = testing::BeckmanData();
  // The analytic objective evaluates through the Magic Trick's kernel, the
  // automatic one through the formula: each agrees with itself bit for
  // bit, the formula's residual is y − F exactly, and the kernel's is the
  // same to round-off (a few units in the last place of the force).
  ObjectiveOptions automatic;
  automatic.residuals.derivatives = Derivatives::kAutomatic;
  const std::unique_ptr<Objective> magic = MakeObjective(MagicTrickModel(), beckman);
  const std::unique_ptr<Objective> formula = MakeObjective(MagicTrickModel(), beckman, automatic);
  ASSERT_NE(magic, nullptr);
  ASSERT_NE(formula, nullptr);
  for (const std::vector<double>& params :
       std::vector<std::vector<double>>{{9.625, 31.0, 2.375}, {5.0, 20.0, 1.5}}) {
    const std::vector<double> r = magic->Residuals(params);
    const std::vector<double> exact = formula->Residuals(params);
    ASSERT_EQ(r.size(), 336u);
    EXPECT_EQ(SumOfSquares(r), magic->ChiSquare(params.data()));
    EXPECT_EQ(SumOfSquares(exact), formula->ChiSquare(params.data()));
    // Row 17: y − F at that row.
    const double row[2] = {beckman.inputs[0][17], beckman.inputs[1][17]};
    const double force = testing::Evaluate<MagicTrick>(params.data(), row);
    EXPECT_EQ(exact[17], beckman.channels[0][17] - force);
    EXPECT_NEAR(r[17], exact[17], 8.0 * std::numeric_limits<double>::epsilon() * std::abs(force));
  }
  const TireData pac89_data = testing::BeckmanData("pac89-fx");
  const std::unique_ptr<Objective> pac89 = MakeObjective(*FindModel("pac89-fx"), pac89_data);
  ASSERT_NE(pac89, nullptr);
  std::vector<double> b(Pacejka89Fx::kFerrari.begin(), Pacejka89Fx::kFerrari.end());
  b[0] = 1.5;
  EXPECT_EQ(SumOfSquares(pac89->Residuals(b)), pac89->ChiSquare(b.data()));
  EXPECT_GT(pac89->ChiSquare(b.data()), 0.0);
  // Two channels, scaled, row by row with the channels of a row together.
  const TireData data = TwoChannelData(kBothChannels);
  const std::unique_ptr<Objective> both = MakeObjective(TwoChannelModel(), data);
  ASSERT_NE(both, nullptr);
  const std::vector<double> p = {9.0, 28.0, 2.2, 8.5, 19.0, 2.1, 0.4, 2.0};
  const std::vector<double> r = both->Residuals(p);
  ASSERT_EQ(r.size(), 2 * static_cast<size_t>(data.num_rows()));
  EXPECT_EQ(both->num_residuals(), 2 * data.num_rows());
  EXPECT_EQ(SumOfSquares(r), both->ChiSquare(p.data()));
  double outputs[2];
  TwoChannelTrick()(p.data(), both->inputs().row(5), AllChannels(2), outputs);
  EXPECT_EQ(r[2 * 5], both->scales()[0] * (data.channels[0][5] - outputs[0]));
  EXPECT_EQ(r[2 * 5 + 1], both->scales()[1] * (data.channels[1][5] - outputs[1]));
}

TEST(ObjectiveValues, ResidualsOfARowRangeAreThatSliceOfAllResiduals) {
  // Rows [begin, end) into a caller's buffer (ComputeResidualStats goes
  // through the rows a block at a time): bit for bit the same slice of
  // Residuals(), weighted or not, for one channel (the kernel) and for two
  // (the formula, channels of a row together). Row weights 1 + r % 3 so
  // that weighting changes every residual.
  TireData beckman = testing::BeckmanData();
  for (int64_t r = 0; r < beckman.num_rows(); ++r) beckman.weights.push_back(1.0 + r % 3);
  const std::unique_ptr<Objective> magic = MakeObjective(MagicTrickModel(), beckman);
  ASSERT_NE(magic, nullptr);
  const std::vector<double> params = {9.625, 31.0, 2.375};
  for (bool weighted : {true, false}) {
    const std::vector<double> all = magic->Residuals(params, weighted);
    std::vector<double> slice(100, std::nan(""));
    magic->Residuals(params, 17, 117, weighted, slice.data());
    EXPECT_EQ(slice, std::vector<double>(all.begin() + 17, all.begin() + 117));
  }
  const TireData data = TwoChannelData(kBothChannels);
  const std::unique_ptr<Objective> both = MakeObjective(TwoChannelModel(), data);
  ASSERT_NE(both, nullptr);
  const std::vector<double> p = {9.0, 28.0, 2.2, 8.5, 19.0, 2.1, 0.4, 2.0};
  const std::vector<double> all = both->Residuals(p);
  std::vector<double> slice(2 * 3);
  both->Residuals(p, 4, 7, true, slice.data());
  EXPECT_EQ(slice, std::vector<double>(all.begin() + 2 * 4, all.begin() + 2 * 7));
}
TEST(ObjectiveValues, FreeValuesRoundTrip) {
  const TireData pac89_data = testing::BeckmanData("pac89-fx");
  ObjectiveOptions options;
  options.free = FreeOnly(FindModel("pac89-fx")->info(), {0, 4, 8});
  const std::unique_ptr<Objective> objective =
      MakeObjective(*FindModel("pac89-fx"), pac89_data, options);
  ASSERT_NE(objective, nullptr);
  std::vector<double> b(Pacejka89Fx::kFerrari.begin(), Pacejka89Fx::kFerrari.end());
  EXPECT_EQ(objective->FreeValues(b), (std::vector<double>{1.65, 229.0, -10.0}));
  const double changed[3] = {1.5, 200.0, -8.0};
  objective->SetFreeValues(changed, &b);
  EXPECT_EQ(b, (std::vector<double>{1.5, 0.0, 1688.0, 0.0, 200.0, 0.0, 0.0, 0.0, -8.0, 0.0, 0.0}));
  // A block spec: its rows, the fitted channel, and the others' values.
  const ResidualBlockSpec block = objective->Block(10, 30, b);
  EXPECT_EQ(block.num_rows(), 20);
  EXPECT_EQ(block.num_residuals(), 20);
  EXPECT_EQ(block.inputs, &objective->inputs());
  EXPECT_EQ(block.channels, (std::vector<int>{0}));
  ASSERT_EQ(block.measured.size(), 1u);
  EXPECT_EQ(block.measured[0], pac89_data.channels[0].data());
  EXPECT_EQ(block.scales, (std::vector<double>{1.0}));
  EXPECT_EQ(block.free, (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(block.values, b);
  // Row groups: Beckman's 16 loads.
  EXPECT_EQ(objective->groups().count(), 16);
}

// ------------------------------------------------------------ the problem

// ½ dχ²/dθ_i by central differences of Objective::ChiSquare.
double HalfChiSquareSlope(const Objective& objective, std::vector<double> params, int i) {
  const double h = 1e-6 * std::max(1.0, std::abs(params[static_cast<size_t>(i)]));
  const double at = params[static_cast<size_t>(i)];
  params[static_cast<size_t>(i)] = at + h;
  const double plus = objective.ChiSquare(params.data());
  params[static_cast<size_t>(i)] = at - h;
  const double minus = objective.ChiSquare(params.data());
  return 0.5 * (plus - minus) / (2.0 * h);
}

// Builds the problem of `objective` at `params` and checks its parameter
// block (the free parameters only), its cost (½χ²) and its gradient
// (central differences of χ²).
void ExpectProblemOfTheFreeParameters(const Objective& objective,
                                      const std::vector<double>& params) {
  std::vector<double> free_values = objective.FreeValues(params);
  const size_t k = free_values.size();
  ceres::Problem problem;
  objective.AddResidualBlocks(params, free_values.data(), &problem);
  ASSERT_EQ(problem.NumParameterBlocks(), 1);
  EXPECT_EQ(problem.ParameterBlockSize(free_values.data()), static_cast<int>(k));
  EXPECT_TRUE(problem.HasParameterBlock(free_values.data()));
  double cost = 0.0;
  std::vector<double> gradient;
  ASSERT_TRUE(problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, &gradient,
                               nullptr));
  const double chi2 = objective.ChiSquare(params.data());
  EXPECT_NEAR(cost, 0.5 * chi2, 1e-12 * chi2);
  ASSERT_EQ(gradient.size(), k);
  double scale = 0.0;
  std::vector<double> expected(k);
  for (size_t j = 0; j < k; ++j) {
    expected[j] = HalfChiSquareSlope(objective, params, objective.free_parameters()[j]);
    scale = std::max(scale, std::abs(expected[j]));
  }
  ASSERT_GT(scale, 0.0);
  for (size_t j = 0; j < k; ++j) {
    EXPECT_NEAR(gradient[j], expected[j], 1e-6 * std::max(scale, std::abs(expected[j])))
        << objective.info().parameters[static_cast<size_t>(objective.free_parameters()[j])].name;
  }
  // The block is the free values themselves: moving them moves the cost.
  free_values[0] *= 1.01;
  std::vector<double> moved = params;
  objective.SetFreeValues(free_values.data(), &moved);
  ASSERT_TRUE(problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr));
  EXPECT_NEAR(cost, 0.5 * objective.ChiSquare(moved.data()), 1e-12 * chi2);
}

TEST(ObjectiveProblem, ParameterBlockHoldsTheFreeParametersOnly) {
  const TireData beckman = testing::BeckmanData();
  for (Derivatives derivatives : {Derivatives::kAnalytic, Derivatives::kAutomatic}) {
    for (bool compress : {true, false}) {
      SCOPED_TRACE(std::string(derivatives == Derivatives::kAnalytic ? "analytic" : "automatic") +
                   (compress ? ", compressed" : ", per row"));
      ObjectiveOptions options;
      options.residuals.derivatives = derivatives;
      options.residuals.compress_blocks = compress;
      options.residuals.rows_per_block = 100;
      for (const std::vector<bool>& free :
           std::vector<std::vector<bool>>{{false, true, false}, {true, false, true}, {}}) {
        options.free = free;
        const std::unique_ptr<Objective> objective =
            MakeObjective(MagicTrickModel(), beckman, options);
        ASSERT_NE(objective, nullptr);
        ExpectProblemOfTheFreeParameters(*objective, {9.0, 30.0, 2.2});
      }
    }
  }
}

TEST(ObjectiveProblem, NothingFreeAddsNoBlock) {
  // Ceres refuses (with a CHECK) a parameter block of size 0: an objective
  // with every parameter fixed, which grid searches and χ² accept, adds no
  // residual block instead.
  const TireData beckman = testing::BeckmanData();
  for (Derivatives derivatives : {Derivatives::kAnalytic, Derivatives::kAutomatic}) {
    ObjectiveOptions options;
    options.residuals.derivatives = derivatives;
    options.free = {false, false, false};
    const std::unique_ptr<Objective> objective = MakeObjective(MagicTrickModel(), beckman, options);
    ASSERT_NE(objective, nullptr);
    EXPECT_GT(objective->ChiSquare(std::vector<double>{9.0, 30.0, 2.2}.data()), 0.0);
    ceres::Problem problem;
    objective->AddResidualBlocks({9.0, 30.0, 2.2}, nullptr, &problem);
    EXPECT_EQ(problem.NumResidualBlocks(), 0);
  }
}

TEST(ObjectiveProblem, AutoDiffBlocksOfOtherModelsAndSeveralChannels) {
  const TireData pac89_data = testing::BeckmanData("pac89-fx");
  ObjectiveOptions options;
  options.free = FreeOnly(FindModel("pac89-fx")->info(), {0, 4, 8});
  const std::unique_ptr<Objective> pac89 =
      MakeObjective(*FindModel("pac89-fx"), pac89_data, options);
  ASSERT_NE(pac89, nullptr);
  std::vector<double> b(Pacejka89Fx::kFerrari.begin(), Pacejka89Fx::kFerrari.end());
  b[0] = 1.5;
  b[4] = 200.0;
  ExpectProblemOfTheFreeParameters(*pac89, b);

  // Both channels, scaled 1/max|y|, the Fy group and the offset free.
  const TireData data = TwoChannelData(kBothChannels);
  for (bool compress : {true, false}) {
    ObjectiveOptions two = Freeing({TwoChannelTrick::kAy, TwoChannelTrick::kBy,
                                    TwoChannelTrick::kPy, TwoChannelTrick::kG,
                                    TwoChannelTrick::kL});
    two.channels = {"fx", "fy"};
    two.residuals.compress_blocks = compress;
    two.residuals.rows_per_block = 50;
    const std::unique_ptr<Objective> objective = MakeObjective(TwoChannelModel(), data, two);
    ASSERT_NE(objective, nullptr);
    ExpectProblemOfTheFreeParameters(*objective, {9.0, 28.0, 2.2, 8.5, 19.0, 2.1, 0.4, 2.0});
  }
}

}  // namespace
}  // namespace tirefit
