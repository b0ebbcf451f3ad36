// Tests of MakeTireData, ParseColumnMap and SubsampleRows
// (tirefit/data/tire_data.h) and GroupRows (tirefit/data/row_groups.h); once
// fit_data_test.cc, when the data were a row-major FitData.
//
// The variables and their default columns come from model_variables.cc:
// x <- slip_ratio, fz <- fz (accepted 0..1e6 N), channel y <- fx. magic-trick
// and pac89-fx take inputs (x, fz); magic-trick-unscaled takes x only. Row r
// of a dataset parsed by ParseCsv came from line r + 2 (dataset.h). The
// row-major layout the formulas read is Model::Prepare's (model.cc,
// PrepareRowMajor). The check that the slip varies moved from the data to
// the objective (objective.cc, CheckSlipVaries), whose messages are asserted
// here as before.

#include "tirefit/data/tire_data.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tirefit/data/row_groups.h"
#include "tirefit/io/csv.h"
#include "tirefit/io/data_file.h"
#include "tirefit/io/dataset.h"
#include "tirefit/models/model.h"
#include "tirefit/solve/objective.h"
#include "tirefit/status.h"

namespace tirefit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const ModelInfo& Info(const char* name) {
  const Model* model = FindModel(name);
  EXPECT_NE(model, nullptr) << name;
  return model->info();
}

Dataset Parse(const std::string& text, const std::string& source = "rig.csv") {
  Dataset dataset;
  const Status status = ParseCsv(text, source, &dataset);
  EXPECT_TRUE(status.ok()) << status.message();
  return dataset;
}

// The status Objective::Create gives `data` (every parameter free).
Status ObjectiveStatus(const char* model, const TireData& data) {
  std::unique_ptr<Objective> objective;
  return Objective::Create(*FindModel(model), data, ObjectiveOptions(), &objective);
}

TEST(MakeTireDataTest, DefaultColumnsLaidOutByColumnAndPreparedRowMajor) {
  // Columns deliberately in a different order from the model's inputs, plus
  // an unused one.
  const Dataset dataset = Parse(
      "fx,note,fz,slip_ratio\n"
      "10,7,1000,0.1\n"
      "20,8,2000,0.2\n"
      "-30,9,3000,-0.3\n");
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), {}, &data);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(data.inputs.size(), 2u);
  EXPECT_EQ(data.num_rows(), 3);
  // inputs[k][r]: k = 0 slip, k = 1 load, in the model's input order.
  EXPECT_EQ(data.inputs[0], (std::vector<double>{0.1, 0.2, -0.3}));
  EXPECT_EQ(data.inputs[1], (std::vector<double>{1000.0, 2000.0, 3000.0}));
  EXPECT_EQ(data.channels, (std::vector<std::vector<double>>{{10.0, 20.0, -30.0}}));
  EXPECT_EQ(data.input_columns, (std::vector<std::string>{"slip_ratio", "fz"}));
  EXPECT_EQ(data.channel_columns, (std::vector<std::string>{"fx"}));
  EXPECT_EQ(data.dataset_columns, (std::vector<std::string>{"fx", "note", "fz", "slip_ratio"}));
  EXPECT_TRUE(data.measures(0));
  EXPECT_EQ(Info("magic-trick").FindInput("fz"), 1);
  // What the formula reads: row-major, (x, Fz) per row.
  PreparedInputs prepared;
  ASSERT_TRUE(FindModel("magic-trick")->Prepare(data, &prepared).ok());
  EXPECT_EQ(prepared.stride, 2);
  EXPECT_EQ(prepared.num_rows(), 3);
  EXPECT_EQ(prepared.rows, (std::vector<double>{0.1, 1000.0, 0.2, 2000.0, -0.3, 3000.0}));
  EXPECT_EQ(prepared.row(2)[0], -0.3);
  EXPECT_EQ(prepared.row(2)[1], 3000.0);
  EXPECT_EQ(prepared.clamped, (std::vector<int64_t>{0, 0}));
}

TEST(MakeTireDataTest, BundledBeckmanFileFitsEveryModel) {
  // datasets/beckman-ferrari-fx.csv has 336 rows of (slip_ratio, fz, fx).
  Dataset dataset;
  const std::string path = std::string(TIREFIT_DATASETS_DIR) + "/beckman-ferrari-fx.csv";
  ASSERT_TRUE(ReadCsv(path, &dataset).ok());
  for (const char* name : {"magic-trick", "pac89-fx"}) {
    TireData data;
    ASSERT_TRUE(MakeTireData(dataset, Info(name), {}, &data).ok()) << name;
    EXPECT_EQ(data.num_rows(), 336);
    ASSERT_EQ(data.inputs.size(), 2u);
    EXPECT_EQ(data.inputs[0].size() + data.inputs[1].size(), 672u);
    EXPECT_EQ(Info(name).FindInput("fz"), 1);
    // First row of the file: -0.2,1,-1.161670983525012.
    EXPECT_EQ(data.inputs[0][0], -0.2);
    EXPECT_EQ(data.inputs[1][0], 1.0);
    EXPECT_EQ(data.channels[0][0], -1.161670983525012);
    EXPECT_EQ(data.source, path);
    EXPECT_EQ(data.RowLocation(335), path + ":337");
  }
}

TEST(MakeTireDataTest, UnscaledModelHasNoLoad) {
  const Dataset dataset = Parse("slip_ratio,fz,fx\n0.1,1000,5\n0.2,2000,6\n");
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick-unscaled"), {}, &data);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(data.inputs.size(), 1u);
  EXPECT_EQ(Info("magic-trick-unscaled").FindInput("fz"), -1);
  EXPECT_EQ(data.inputs[0], (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(data.channels[0], (std::vector<double>{5.0, 6.0}));
  // It needs no fz column at all.
  const Dataset no_load = Parse("slip_ratio,fx\n0.1,5\n0.2,6\n");
  EXPECT_TRUE(MakeTireData(no_load, Info("magic-trick-unscaled"), {}, &data).ok());
}

TEST(MakeTireDataTest, RemappedColumns) {
  const Dataset dataset = Parse(
      "kappa,Fz_N,Fx_N,fx\n"
      "0.05,4000,900,1\n"
      "0.10,4000,1500,1\n");
  ColumnMap columns;
  ASSERT_TRUE(ParseColumnMap("x:kappa,fz:Fz_N,y:Fx_N", Info("magic-trick"), &columns).ok());
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), columns, &data);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(data.inputs, (std::vector<std::vector<double>>{{0.05, 0.10}, {4000.0, 4000.0}}));
  // y comes from Fx_N, not from the default column fx that is also present.
  EXPECT_EQ(data.channels[0], (std::vector<double>{900.0, 1500.0}));
  EXPECT_EQ(data.channel_columns[0], "Fx_N");
  EXPECT_EQ(data.input_columns, (std::vector<std::string>{"kappa", "Fz_N"}));
}

TEST(MakeTireDataTest, PartialRemapKeepsOtherDefaults) {
  const Dataset dataset = Parse("s,fz,fx\n0.1,10,1\n0.2,20,2\n");
  ColumnMap columns;
  ASSERT_TRUE(ParseColumnMap("x:s", Info("pac89-fx"), &columns).ok());
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, Info("pac89-fx"), columns, &data).ok());
  EXPECT_EQ(data.inputs, (std::vector<std::vector<double>>{{0.1, 0.2}, {10.0, 20.0}}));
  EXPECT_EQ(data.channels[0], (std::vector<double>{1.0, 2.0}));
}

TEST(MakeTireDataTest, MissingColumnListsAvailableColumns) {
  const Dataset dataset = Parse("slip,load,force\n0.1,1,2\n0.2,1,2\n");
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), {}, &data);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), StartsWith("rig.csv: "));
  EXPECT_THAT(status.message(), HasSubstr("no column 'slip_ratio' for variable 'x'"));
  EXPECT_THAT(status.message(), HasSubstr("columns: slip, load, force"));
  EXPECT_THAT(status.message(), HasSubstr("--columns=x:COLUMN"));
}

// Read keeping only the model's columns (as the CLI reads), a file with
// none of them keeps no column: the missing column is still the error, not
// "no data rows" (a regression the doc check caught).
TEST(MakeTireDataTest, MissingColumnWhenOnlyTheModelsColumnsAreKept) {
  DataFileOptions options;
  options.columns = ColumnsForModel(Info("magic-trick"), {});
  Dataset dataset;
  ASSERT_TRUE(ParseDataFile("slip,load,force\n0.1,1,2\n0.2,1,2\n", "rig.csv", options, &dataset).ok());
  ASSERT_EQ(dataset.num_columns(), 0);
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), {}, &data);
  EXPECT_THAT(status.message(), HasSubstr("rig.csv: no column 'slip_ratio' for variable 'x'"));
  EXPECT_THAT(status.message(), HasSubstr("columns: slip, load, force"));
}

TEST(MakeTireDataTest, MissingRemappedColumn) {
  const Dataset dataset = Parse("slip_ratio,fz,fx\n0.1,1,2\n0.2,1,2\n");
  ColumnMap columns;
  ASSERT_TRUE(ParseColumnMap("y:Fx", Info("magic-trick"), &columns).ok());
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), columns, &data);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), HasSubstr("no column 'Fx' for variable 'y'"));
  EXPECT_THAT(status.message(), HasSubstr("columns: slip_ratio, fz, fx"));
}

TEST(MakeTireDataTest, ChannelWithoutItsColumnIsNotMeasured) {
  // A channel's default column may be absent: the data do not measure it,
  // and only an objective that fits it refuses them (objective.cc).
  const Dataset dataset = Parse("slip_ratio,fz,force\n0.1,1000,2\n0.2,1000,3\n");
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, Info("magic-trick"), {}, &data).ok());
  EXPECT_FALSE(data.measures(0));
  EXPECT_TRUE(data.channels[0].empty());
  EXPECT_EQ(data.channel_columns[0], "");
  EXPECT_EQ(data.num_rows(), 2);
  const Status status = ObjectiveStatus("magic-trick", data);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(),
            "rig.csv: no column for channel 'y', which the free parameters act on (default "
            "column 'fx'; columns: slip_ratio, fz, force; map one with --columns=y:COLUMN)");
}

TEST(MakeTireDataTest, UnknownVariableInMapIsRejected) {
  // A map built by hand, bypassing ParseColumnMap.
  const Dataset dataset = Parse("slip_ratio,fx\n0.1,2\n0.2,3\n");
  TireData data;
  const Status status =
      MakeTireData(dataset, Info("magic-trick-unscaled"), {{"fz", "fx"}}, &data);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), HasSubstr("no variable 'fz'"));
}

TEST(MakeTireDataTest, LoadOutsideRangeNamesFileAndLine) {
  // Rows 0..3 are lines 2..5; the bad load is on line 4 in each case.
  for (const char* bad : {"-1", "1000000.5", "1e7", "-0.001"}) {
    SCOPED_TRACE(bad);
    const Dataset dataset = Parse(std::string("slip_ratio,fz,fx\n") + "0.1,1000,1\n" +
                                  "0.2,1000,2\n" + "0.3," + bad + ",3\n" + "0.4,1000,4\n");
    TireData data;
    const Status status = MakeTireData(dataset, Info("magic-trick"), {}, &data);
    EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
    EXPECT_THAT(status.message(), StartsWith("rig.csv:4: "));
    EXPECT_THAT(status.message(), HasSubstr("column 'fz'"));
    EXPECT_THAT(status.message(), HasSubstr("outside 0..1e+06 N"));
  }
}

TEST(MakeTireDataTest, RemappedLoadOutsideRangeNamesTheColumn) {
  const Dataset dataset = Parse("slip_ratio,Fz_N,fx\n0.1,-5,1\n0.2,1,2\n");
  ColumnMap columns = {{"fz", "Fz_N"}};
  TireData data;
  const Status status = MakeTireData(dataset, Info("pac89-fx"), columns, &data);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), StartsWith("rig.csv:2: column 'Fz_N': fz = -5 "));
}

TEST(MakeTireDataTest, RowLocationFollowsFirstLine) {
  // A dataset whose rows start on line 10 of its source.
  Dataset dataset("log.csv", 10);
  ASSERT_TRUE(dataset.AddColumn("slip_ratio", {0.1, 0.2, 0.3}).ok());
  ASSERT_TRUE(dataset.AddColumn("fz", {1.0, 2.0, 2e6}).ok());
  ASSERT_TRUE(dataset.AddColumn("fx", {1.0, 2.0, 3.0}).ok());
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), {}, &data);
  EXPECT_THAT(status.message(), StartsWith("log.csv:12: "));
  // TireData keeps the first line for its own messages.
  Dataset good("log.csv", 10);
  ASSERT_TRUE(good.AddColumn("slip_ratio", {0.1, 0.2, 0.3}).ok());
  ASSERT_TRUE(good.AddColumn("fz", {1.0, 2.0, 3.0}).ok());
  ASSERT_TRUE(MakeTireData(good, Info("magic-trick"), {}, &data).ok());
  EXPECT_EQ(data.first_line, 10);
  EXPECT_EQ(data.RowLocation(2), "log.csv:12");
}

TEST(MakeTireDataTest, LoadLimitsAreInclusive) {
  // 0 N and exactly 1e6 N (1 MN) are inside the accepted range.
  const Dataset dataset = Parse("slip_ratio,fz,fx\n0.1,0,1\n0.2,1e6,2\n0.3,1000000,3\n");
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), {}, &data);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(data.inputs, (std::vector<std::vector<double>>{{0.1, 0.2, 0.3}, {0.0, 1e6, 1e6}}));
}

TEST(MakeTireDataTest, UnscaledModelIgnoresBadLoads) {
  // A model without a load input does not check the fz column.
  const Dataset dataset = Parse("slip_ratio,fz,fx\n0.1,-7,1\n0.2,-7,2\n");
  TireData data;
  EXPECT_TRUE(MakeTireData(dataset, Info("magic-trick-unscaled"), {}, &data).ok());
}

TEST(MakeTireDataTest, AllRowsSameSlipIsRejectedByTheObjective) {
  // The data are accepted (the slip check moved to the objective, which
  // knows the fitted channels and so which slip input must vary).
  const Dataset dataset = Parse("slip_ratio,fz,fx\n0.05,1000,1\n0.05,2000,2\n0.05,3000,3\n");
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, Info("magic-trick"), {}, &data).ok());
  const Status status = ObjectiveStatus("magic-trick", data);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), StartsWith("rig.csv: "));
  EXPECT_THAT(status.message(), HasSubstr("every row has the same x = 0.05"));
}

TEST(MakeTireDataTest, SingleRowIsRejectedAsSameSlip) {
  const Dataset dataset = Parse("slip_ratio,fz,fx\n0.05,1000,1\n");
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, Info("magic-trick"), {}, &data).ok());
  EXPECT_EQ(ObjectiveStatus("magic-trick", data).code(), StatusCode::kInvalidInput);
}

TEST(MakeTireDataTest, EmptyDatasetIsRejected) {
  // Columns present but no rows (a Dataset built in code): must be an error,
  // not a read past the end of the slip column.
  Dataset dataset("empty");
  ASSERT_TRUE(dataset.AddColumn("slip_ratio", {}).ok());
  ASSERT_TRUE(dataset.AddColumn("fz", {}).ok());
  ASSERT_TRUE(dataset.AddColumn("fx", {}).ok());
  TireData data;
  const Status status = MakeTireData(dataset, Info("magic-trick"), {}, &data);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), StartsWith("empty: "));
}

TEST(MakeTireDataTest, RejectedDataLeavesOutputUnchanged) {
  TireData data;
  data.source = "kept";
  data.inputs = {{1.0}, {2.0}, {3.0}, {4.0}, {5.0}};
  data.channels = {{42.0}};
  const Dataset dataset = Parse("slip_ratio,fz,fx\n0.1,-1,1\n0.2,1,2\n");
  ASSERT_FALSE(MakeTireData(dataset, Info("magic-trick"), {}, &data).ok());
  EXPECT_EQ(data.source, "kept");
  EXPECT_EQ(data.inputs.size(), 5u);
  EXPECT_EQ(data.channels, (std::vector<std::vector<double>>{{42.0}}));
}

// --------------------------------------------------- SubsampleRows, GroupRows

TEST(SubsampleRowsTest, OneRowPerWindowThatStillNamesItsLine) {
  Dataset dataset;
  ASSERT_TRUE(ReadCsv(std::string(TIREFIT_DATASETS_DIR) + "/beckman-ferrari-fx.csv", &dataset).ok());
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, Info("magic-trick"), {}, &data).ok());
  // 336 rows into at most 100: windows of ceil(336/100) = 4 rows, 84 of
  // them; window k gives its row k mod 4: rows 0, 5, 10, 15, 16, 21, ...
  const TireData subsample = SubsampleRows(data, 100);
  ASSERT_EQ(subsample.num_rows(), 84);
  for (int64_t k = 0; k < 84; ++k) {
    const size_t row = static_cast<size_t>(4 * k + k % 4);
    EXPECT_EQ(subsample.inputs[0][static_cast<size_t>(k)], data.inputs[0][row]) << k;
    EXPECT_EQ(subsample.inputs[1][static_cast<size_t>(k)], data.inputs[1][row]) << k;
    EXPECT_EQ(subsample.channels[0][static_cast<size_t>(k)], data.channels[0][row]) << k;
    EXPECT_EQ(subsample.RowLocation(k), data.RowLocation(static_cast<int64_t>(row))) << k;
  }
  // Row 1 of the subsample is row 5 of the data, line 7 of the file.
  EXPECT_EQ(subsample.RowLocation(1), data.source + ":7");
  // A subsample of a subsample still names the file's lines.
  const TireData again = SubsampleRows(subsample, 42);
  EXPECT_EQ(again.RowLocation(1), subsample.RowLocation(3));
  // No more rows than asked for: the data as they are.
  EXPECT_EQ(SubsampleRows(data, 336).num_rows(), 336);
  EXPECT_TRUE(SubsampleRows(data, 336).lines.empty());
  EXPECT_EQ(SubsampleRows(data, 0).num_rows(), 336);
}

TEST(SubsampleRowsTest, SweepsAsLongAsTheWindowKeepEveryPoint) {
  // 1500 loads × a sweep of 3 slips, into 500 rows: windows of 3 rows, each
  // one sweep. Every 3rd row would keep one slip of the three (and leave
  // the seeding no slip to fit); one row per window at offset k mod 3
  // keeps all three, equally often.
  Dataset dataset("sweeps.csv");
  std::vector<double> slip, load, force;
  for (int l = 0; l < 1500; ++l) {
    for (double x : {-0.1, 0.0, 0.1}) {
      slip.push_back(x);
      load.push_back(1000.0 + l);
      force.push_back(x * (1000.0 + l));
    }
  }
  ASSERT_TRUE(dataset.AddColumn("slip_ratio", slip).ok());
  ASSERT_TRUE(dataset.AddColumn("fz", load).ok());
  ASSERT_TRUE(dataset.AddColumn("fx", force).ok());
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, Info("magic-trick"), {}, &data).ok());
  const TireData subsample = SubsampleRows(data, 1500);
  ASSERT_EQ(subsample.num_rows(), 1500);
  int count[3] = {0, 0, 0};
  for (double x : subsample.inputs[0]) ++count[static_cast<int>(std::lround(x / 0.1)) + 1];
  EXPECT_EQ(count[0], 500);
  EXPECT_EQ(count[1], 500);
  EXPECT_EQ(count[2], 500);
}

TEST(GroupRowsTest, OneGroupPerLoadInOrderOfFirstAppearance) {
  // Beckman's rows are slip-major over 16 loads 1, 501, ..., 7501 N: 16
  // groups of 21 rows, row r in group r mod 16.
  Dataset dataset;
  ASSERT_TRUE(ReadCsv(std::string(TIREFIT_DATASETS_DIR) + "/beckman-ferrari-fx.csv", &dataset).ok());
  TireData data;
  ASSERT_TRUE(MakeTireData(dataset, Info("magic-trick"), {}, &data).ok());
  const RowGroups groups = GroupRows(data, Info("magic-trick"));
  EXPECT_EQ(groups.key_names, (std::vector<std::string>{"fz"}));
  ASSERT_EQ(groups.count(), 16);
  for (int32_t g = 0; g < 16; ++g) {
    EXPECT_EQ(groups.keys[g], (std::vector<double>{1.0 + 500.0 * g})) << g;
    EXPECT_EQ(groups.rows[g], 21) << g;
  }
  for (size_t r = 0; r < 336; ++r) EXPECT_EQ(groups.group[r], static_cast<int32_t>(r % 16)) << r;
  // A model without a load input: one group of every row.
  TireData unscaled;
  ASSERT_TRUE(MakeTireData(dataset, Info("magic-trick-unscaled"), {}, &unscaled).ok());
  const RowGroups one = GroupRows(unscaled, Info("magic-trick-unscaled"));
  EXPECT_TRUE(one.key_names.empty());
  ASSERT_EQ(one.count(), 1);
  EXPECT_EQ(one.rows[0], 336);
}

// ------------------------------------------------------------ ParseColumnMap

TEST(ParseColumnMapTest, ParsesPairs) {
  ColumnMap columns = {{"stale", "entry"}};  // replaced, not merged
  const Status status = ParseColumnMap("y:Fx N,x:kappa", Info("magic-trick"), &columns);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(columns, (ColumnMap{{"x", "kappa"}, {"y", "Fx N"}}));
}

TEST(ParseColumnMapTest, EmptySpecIsEmptyMap) {
  ColumnMap columns = {{"x", "a"}};
  ASSERT_TRUE(ParseColumnMap("", Info("magic-trick"), &columns).ok());
  EXPECT_TRUE(columns.empty());
}

TEST(ParseColumnMapTest, ColumnNameMayContainColon) {
  // Only the first colon separates VAR from COLUMN.
  ColumnMap columns;
  ASSERT_TRUE(ParseColumnMap("y:fx:raw", Info("magic-trick"), &columns).ok());
  EXPECT_EQ(columns.at("y"), "fx:raw");
}

TEST(ParseColumnMapTest, UnknownVariableListsVariables) {
  ColumnMap columns;
  const Status status = ParseColumnMap("x:a,load:b", Info("magic-trick"), &columns);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(),
            "--columns: model magic-trick has no variable 'load' (variables: x, fz, y)");
}

TEST(ParseColumnMapTest, FzIsUnknownToUnscaledModel) {
  ColumnMap columns;
  const Status status = ParseColumnMap("fz:load", Info("magic-trick-unscaled"), &columns);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), HasSubstr("(variables: x, y)"));
}

TEST(ParseColumnMapTest, VariableMappedTwice) {
  ColumnMap columns;
  const Status status = ParseColumnMap("x:a,y:b,x:c", Info("magic-trick"), &columns);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), "--columns: variable 'x' mapped twice");
}

TEST(ParseColumnMapTest, MalformedItems) {
  for (const char* spec : {"x", "x:", ":a", "x=a", "x:a,", ","}) {
    SCOPED_TRACE(spec);
    ColumnMap columns;
    const Status status = ParseColumnMap(spec, Info("magic-trick"), &columns);
    EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
    EXPECT_THAT(status.message(), StartsWith("--columns: "));
    EXPECT_THAT(status.message(), HasSubstr("is not VAR:COLUMN"));
  }
}

}  // namespace
}  // namespace tirefit
