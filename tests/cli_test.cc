// End-to-end tests of the real tirefit binary (TIREFIT_CLI), run through the
// shell with stdout and stderr captured to files in a per-test directory.
//
// Where the expected values come from:
//  - Beckman's article prints, for his grid A=9.5:9.75:0.125,
//    B=30.5:31.5:0.125, P=2.25:2.5:0.125 (3 x 9 x 3 = 81 cells) on his
//    Ferrari data, the best cell (9.625, 31.0, 2.375) with chi-square
//    2.89942e7.
//  - The bundled datasets/beckman-ferrari-fx.csv is that data: Genta's
//    Ferrari Pacejka '89 set (b0 = 1.65, b2 = 1688, b4 = 229, b8 = -10, the
//    other coefficients 0) evaluated on Beckman's Do loops, 21 slips x 16
//    loads = 336 rows, so a pac89-fx fit must recover the set to round-off.
//  - Exit codes and message shapes are the CLI's contract (command_line.h):
//    0 ok, 2 bad input or usage, 1 a fit that did not converge; errors are
//    one line "tirefit: ..." on stderr.
//  - The CSV report is numeric columns (reporter.h, CsvReporter): one
//    quantity a line, plain labels (A, chi2, rms, stderr_A, converged as
//    1/0), numbers in the shortest form that reads back exactly.
//  - `fit` seeds by default (seeding.h): candidate starts fitted on a
//    subsample, the best fitted on all rows. Tests whose premise is the plain
//    local fit from --start say --seeding=none.

#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <ostream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "tirefit/io/csv.h"
#include "util/numbers.h"

namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
using Json = nlohmann::json;

const std::string kBundled = std::string(TIREFIT_DATASETS_DIR) + "/beckman-ferrari-fx.csv";
// MFeval's example property files (tests/data/tir/README.md).
const std::string kMf61 = std::string(TIREFIT_TEST_DATA_DIR) + "/tir/MagicFormula61_Paramerters.tir";
const std::string kMf52 = std::string(TIREFIT_TEST_DATA_DIR) + "/tir/MagicFormula52_Paramerters.tir";
const std::string kPacejkaBook =
    std::string(TIREFIT_TEST_DATA_DIR) + "/tir/PacejkaBook_Defaults.tir";

using tirefit::testing::Exists;
using tirefit::testing::ExpectOneLine;
using tirefit::testing::ListDir;
using tirefit::testing::ReadFile;
using tirefit::testing::Result;
using tirefit::testing::WriteFile;

class CliTest : public tirefit::testing::CliFixture {};

double RelativeError(double value, double expected) {
  return std::abs(value - expected) / std::abs(expected);
}

TEST_F(CliTest, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  // --json=victim.csv on --data=victim.csv would replace the data with the
  // report (issue 8): refused before any work, the file untouched.
  const std::string victim = Path("victim.csv");
  WriteFile(victim, ReadFile(kBundled));
  for (const char* output : {"--json=", "--residuals="}) {
    const Result result = Run({"fit", "--data=" + victim, std::string(output) + victim});
    EXPECT_EQ(result.exit_code, 2) << output;
    EXPECT_THAT(result.err, HasSubstr("is the file --data reads; it would be overwritten"));
    ExpectOneLine(result.err);
    EXPECT_EQ(ReadFile(victim), ReadFile(kBundled));
  }
  // Also through another name of the same file.
  const Result linked = Run({"fit", "--data=" + victim, "--json=" + dir_ + "/./victim.csv"});
  EXPECT_EQ(linked.exit_code, 2) << linked.err;
  const std::string tir = Path("start.tir");
  WriteFile(tir, ReadFile(kMf61));
  const Result tir_out = Run({"fit", "--tir=" + tir, "--tir-out=" + tir, "--free=PDY1"});
  EXPECT_EQ(tir_out.exit_code, 2) << tir_out.err;
  EXPECT_THAT(tir_out.err, HasSubstr("--tir-out=" + tir + " is the file --tir reads"));
  EXPECT_EQ(ReadFile(tir), ReadFile(kMf61));
}

// ------------------------------------------------------------------ compare

TEST_F(CliTest, CompareWithNoFlagsPrintsBeckmansTable) {
  const Result result = Run({"compare"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  // Header: model, data and row count (21 slips x 16 loads).
  EXPECT_THAT(result.out, StartsWith("magic-trick on "));
  EXPECT_THAT(result.out, HasSubstr("beckman-ferrari-fx.csv (336 rows)"));
  EXPECT_THAT(result.out, HasSubstr("grid (archaeological)"));
  EXPECT_THAT(result.out, HasSubstr("Ceres (from the grid's best cell)"));
  // Beckman's best cell and chi-square as printed in his article.
  EXPECT_THAT(result.out, HasSubstr("9.625"));
  EXPECT_THAT(result.out, HasSubstr("2.375"));
  EXPECT_THAT(result.out, HasSubstr("2.89942e+07"));
  EXPECT_THAT(result.out, HasSubstr("yes (CONVERGENCE)"));
  EXPECT_THAT(result.out, HasSubstr("Ceres lowers chi-square by"));
}

TEST_F(CliTest, CompareJsonHasTheDocumentedKeys) {
  const Json json = RunJson({"compare"});
  EXPECT_EQ(json["model"], "magic-trick");
  EXPECT_THAT(json["data"]["path"].get<std::string>(), EndsWith("beckman-ferrari-fx.csv"));
  EXPECT_EQ(json["data"]["rows"], 336);

  const Json& grid = json["grid"];
  // Grid values are exact binary fractions: Beckman's (9.625, 31.0, 2.375).
  EXPECT_EQ(grid["params"]["A"].get<double>(), 9.625);
  EXPECT_EQ(grid["params"]["B"].get<double>(), 31.0);
  EXPECT_EQ(grid["params"]["P"].get<double>(), 2.375);
  const double grid_chi2 = grid["chi2"].get<double>();
  // Beckman prints 2.89942e7; the full value is 28994173.68 (this code's
  // regression value, which agrees with the printed 6 digits).
  char six_digits[32];
  std::snprintf(six_digits, sizeof(six_digits), "%.6g", grid_chi2);
  EXPECT_STREQ(six_digits, "2.89942e+07");
  EXPECT_NEAR(grid_chi2, 28994173.68, 0.01);
  EXPECT_EQ(grid["cells"], 81);
  ASSERT_TRUE(grid["seconds"].is_number());
  EXPECT_GE(grid["seconds"].get<double>(), 0.0);

  const Json& fit = json["fit"];
  for (const char* name : {"A", "B", "P"}) {
    ASSERT_TRUE(fit["params"][name].is_number()) << name;
  }
  const double fit_chi2 = fit["chi2"].get<double>();
  EXPECT_LT(fit_chi2, grid_chi2);
  EXPECT_GT(fit_chi2, 0.0);
  // rms = sqrt(chi2 / rows) by definition.
  EXPECT_NEAR(fit["rms"].get<double>(), std::sqrt(fit_chi2 / 336.0), 1e-9 * fit_chi2);
  ASSERT_TRUE(fit["iterations"].is_number_integer());
  EXPECT_GT(fit["iterations"].get<int>(), 0);
  EXPECT_EQ(fit["converged"], true);
  EXPECT_EQ(fit["termination"], "CONVERGENCE");
  ASSERT_TRUE(fit["seconds"].is_number());
  EXPECT_GE(fit["seconds"].get<double>(), 0.0);
  // The fit starts from the grid's best cell and stays close to it.
  EXPECT_LT(RelativeError(fit["params"]["A"].get<double>(), 9.625), 0.05);
  EXPECT_LT(RelativeError(fit["params"]["B"].get<double>(), 31.0), 0.05);
  EXPECT_LT(RelativeError(fit["params"]["P"].get<double>(), 2.375), 0.05);
  // Only the report is left in the directory: no temporary files.
  EXPECT_EQ(ListDir(dir_), (std::vector<std::string>{"report.json"}));
}

TEST_F(CliTest, GridJsonHasGridFieldsAtTopLevel) {
  const Json json = RunJson({"grid"});
  EXPECT_EQ(json["model"], "magic-trick");
  EXPECT_EQ(json["data"]["rows"], 336);
  EXPECT_FALSE(json.contains("grid"));
  EXPECT_FALSE(json.contains("fit"));
  EXPECT_EQ(json["params"]["A"].get<double>(), 9.625);
  EXPECT_EQ(json["params"]["B"].get<double>(), 31.0);
  EXPECT_EQ(json["params"]["P"].get<double>(), 2.375);
  EXPECT_NEAR(json["chi2"].get<double>(), 28994173.68, 0.01);
  EXPECT_EQ(json["cells"], 81);
  EXPECT_TRUE(json["seconds"].is_number());
  EXPECT_FALSE(json.contains("converged"));
}

TEST_F(CliTest, FitJsonHasFitFieldsAtTopLevel) {
  const Json json = RunJson({"fit"});
  EXPECT_EQ(json["model"], "magic-trick");
  EXPECT_EQ(json["data"]["rows"], 336);
  EXPECT_FALSE(json.contains("grid"));
  EXPECT_FALSE(json.contains("fit"));
  EXPECT_FALSE(json.contains("cells"));
  EXPECT_EQ(json["converged"], true);
  EXPECT_EQ(json["termination"], "CONVERGENCE");
  EXPECT_TRUE(json["iterations"].is_number_integer());
  EXPECT_TRUE(json["params"]["A"].is_number());
  // From the model's start (10, 30, 2.5) the fit must beat Beckman's grid.
  EXPECT_LT(json["chi2"].get<double>(), 28994173.68);
}

TEST_F(CliTest, FormatJsonOnStdout) {
  const Result result = Run({"compare", "--format=json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Json json = Json::parse(result.out, nullptr, false);
  ASSERT_FALSE(json.is_discarded()) << result.out;
  EXPECT_EQ(json["grid"]["cells"], 81);
  EXPECT_EQ(json["grid"]["params"]["A"].get<double>(), 9.625);
  EXPECT_EQ(json["fit"]["converged"], true);
}

// The lines of a CSV report, label -> the cells after it.
std::map<std::string, std::vector<std::string>> CsvCells(const std::string& text) {
  std::map<std::string, std::vector<std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    size_t begin = 0;
    for (size_t comma = line.find(','); ; comma = line.find(',', begin)) {
      cells.push_back(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    const std::string label = cells.front();
    cells.erase(cells.begin());
    lines[label] = cells;
  }
  return lines;
}

TEST_F(CliTest, FormatCsvOnStdout) {
  using Cells = std::vector<std::string>;
  const Result compare = Run({"compare", "--format=csv"});
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  EXPECT_THAT(compare.out, StartsWith("quantity,grid,fit\nA,9.625,"));
  EXPECT_THAT(compare.out, HasSubstr("\nB,31,"));
  EXPECT_THAT(compare.out, HasSubstr("\nP,2.375,"));
  const auto cells = CsvCells(compare.out);
  // Beckman's printed chi-square, 2.89942e7, now in full.
  char six_digits[32];
  std::snprintf(six_digits, sizeof(six_digits), "%.6g", std::stod(cells.at("chi2").at(0)));
  EXPECT_STREQ(six_digits, "2.89942e+07");
  EXPECT_NEAR(std::stod(cells.at("chi2").at(0)), 28994173.68, 0.01);
  EXPECT_LT(std::stod(cells.at("chi2").at(1)), std::stod(cells.at("chi2").at(0)));
  EXPECT_EQ(cells.at("cells"), (Cells{"81", ""}));
  EXPECT_EQ(cells.at("converged"), (Cells{"", "1"}));
  EXPECT_EQ(cells.at("stderr_A").at(0), "");

  const Result grid = Run({"grid", "--format=csv"});
  ASSERT_EQ(grid.exit_code, 0) << grid.err;
  EXPECT_THAT(grid.out, StartsWith("quantity,grid\nA,9.625\n"));

  const Result fit = Run({"fit", "--format=csv"});
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  EXPECT_THAT(fit.out, StartsWith("quantity,fit\nA,"));
  EXPECT_THAT(fit.out, HasSubstr("\nconverged,1\n"));
}

// --------------------------------------------------------------------- help

TEST_F(CliTest, EverySubcommandHelpListsItsFlags) {
  // The flag lists of main.cc's command table.
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"compare", {"data", "model", "tir", "columns", "grid", "start", "free", "fix", "channels",
                   "bounds", "linear_solver", "curvature", "max_iterations", "threads", "progress",
                   "json",
                   "format"}},
      {"grid", {"data", "model", "tir", "columns", "grid", "start", "channels", "threads",
                "progress", "json", "format"}},
      {"fit", {"data", "model", "tir", "columns", "start", "free", "fix", "channels", "bounds",
               "linear_solver", "curvature", "max_iterations", "seeding", "threads", "tir_out",
               "json",
               "format"}},
      {"synth", {"model", "tir", "params", "ranges", "columns", "noise", "seed", "out"}},
  };
  for (const auto& [name, flags] : commands) {
    SCOPED_TRACE(name);
    const Result result = Run({name, "--help"});
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_THAT(result.out, StartsWith("usage: tirefit " + name));
    for (const std::string& flag : flags) {
      EXPECT_THAT(result.out, HasSubstr("  --" + flag + " (")) << flag;
    }
  }
  // A flag of another subcommand is not listed.
  EXPECT_THAT(Run({"grid", "--help"}).out, Not(HasSubstr("--fix")));
  EXPECT_THAT(Run({"synth", "--help"}).out, Not(HasSubstr("--data")));
}

TEST_F(CliTest, TopLevelHelpAndNoArguments) {
  const Result help = Run({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, StartsWith("usage: tirefit COMMAND"));
  for (const char* name : {"compare", "grid", "fit", "synth"}) {
    EXPECT_THAT(help.out, HasSubstr(std::string("\n  ") + name + " "));
  }
  // "tirefit help COMMAND" is that command's --help.
  const Result help_fit = Run({"help", "fit"});
  EXPECT_EQ(help_fit.exit_code, 0);
  EXPECT_EQ(help_fit.out, Run({"fit", "--help"}).out);
  EXPECT_THAT(help_fit.out, StartsWith("usage: tirefit fit"));
  const Result none = Run({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, StartsWith("usage: tirefit COMMAND"));
  EXPECT_TRUE(none.out.empty());
}

TEST_F(CliTest, HelpOfAnUnknownCommandExits2) {
  // As for an unknown command: the name, then the usage, on stderr.
  const Result result = Run({"help", "nosuch"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, StartsWith("tirefit: unknown command 'nosuch'\nusage: tirefit COMMAND"));
  EXPECT_TRUE(result.out.empty()) << result.out;
}

// The help text of one flag in `help`: its "  --NAME (...)" line and the
// type line after it.
std::string FlagHelp(const std::string& help, const std::string& flag) {
  const size_t begin = help.find("  --" + flag + " (");
  if (begin == std::string::npos) return "";
  const size_t type = help.find("\n      type:", begin);
  return help.substr(begin, help.find('\n', type + 1) - begin);
}

TEST_F(CliTest, HelpSaysWhatEachCommandDoesWithAFlag) {
  const std::string eval = Run({"eval", "--help"}).out;
  // eval requires --data and has no default model; its usage names every
  // flag it takes.
  EXPECT_THAT(FlagHelp(eval, "data"), HasSubstr("(required)"));
  EXPECT_THAT(FlagHelp(eval, "data"), Not(HasSubstr("bundled")));
  EXPECT_THAT(FlagHelp(eval, "model"), HasSubstr("this or --tir is required"));
  EXPECT_THAT(FlagHelp(eval, "model"), Not(HasSubstr("default")));
  EXPECT_THAT(eval, StartsWith("usage: tirefit eval (--tir=FILE | --model=NAME) --data=IN.csv "
                               "--out=OUT.csv\n       [--columns=VAR:COLUMN,...] "
                               "[--params=NAME=v,...]\n"));
  const std::string synth = Run({"synth", "--help"}).out;
  EXPECT_THAT(FlagHelp(synth, "model"), HasSubstr("(default: pac89-fx)"));
  EXPECT_THAT(synth, HasSubstr("[--model=NAME | --tir=FILE]"));
  EXPECT_THAT(synth, HasSubstr("[--columns=VAR:COLUMN,...]"));
  // info prints console or json only.
  const std::string info = Run({"info", "--help"}).out;
  EXPECT_THAT(FlagHelp(info, "format"), HasSubstr("console or json)"));
  EXPECT_THAT(FlagHelp(info, "format"), Not(HasSubstr("csv")));
  EXPECT_THAT(FlagHelp(info, "tir"), HasSubstr("(required)"));
  // The Magic Trick's columns are not every model's defaults.
  const std::string fit = Run({"fit", "--help"}).out;
  EXPECT_THAT(FlagHelp(fit, "columns"), Not(HasSubstr("defaults x:slip_ratio, fz:fz, y:fx")));
  EXPECT_THAT(FlagHelp(fit, "columns"), HasSubstr("its name, except x (slip_ratio) and y (fx)"));
  // A --tir fit frees every coefficient of the file's version by default;
  // --plan works with built-in models too.
  EXPECT_THAT(FlagHelp(fit, "free"), HasSubstr("of a --tir file, every coefficient"));
  EXPECT_THAT(FlagHelp(fit, "plan"), Not(HasSubstr("with --tir")));
  EXPECT_THAT(fit, HasSubstr("tirefit fit [--model=NAME | --tir=FILE] --plan=PLAN.json"));
  EXPECT_THAT(FlagHelp(fit, "bounds"), HasSubstr("--no-bounds"));
  // A flag without a default shows none (not `default: ""`).
  EXPECT_THAT(FlagHelp(fit, "json"), EndsWith("type: string"));
  EXPECT_THAT(FlagHelp(fit, "seeding"), EndsWith("type: string  default: default"));
  // grid's channels follow the searched parameters.
  EXPECT_THAT(FlagHelp(Run({"grid", "--help"}).out, "channels"),
              HasSubstr("those the searched parameters act on"));
}

TEST_F(CliTest, BooleanFlagsTakeDashesAndMessagesSpellFlagsAsTyped) {
  // --no-bounds is --nobounds: P = 0.9 is outside P's bounds 1..20 and is
  // accepted only without them.
  const std::vector<std::string> fit = {"fit", "--start=P=0.9", "--seeding=none", "--format=csv"};
  std::vector<std::string> with_bounds = fit, nobounds = fit, no_dash_bounds = fit;
  nobounds.push_back("--nobounds");
  no_dash_bounds.push_back("--no-bounds");
  EXPECT_EQ(Run(with_bounds).exit_code, 2);
  const Result undashed = Run(nobounds);
  const Result dashed = Run(no_dash_bounds);
  EXPECT_EQ(dashed.exit_code, 0) << dashed.err;
  EXPECT_EQ(undashed.exit_code, 0) << undashed.err;
  EXPECT_EQ(dashed.out.substr(0, dashed.out.find("\nseconds,")),
            undashed.out.substr(0, undashed.out.find("\nseconds,")));
  const Result no_progress = Run({"grid", "--no-progress", "--format=csv"});
  EXPECT_EQ(no_progress.exit_code, 0) << no_progress.err;
  // Messages echo the flag as the user typed it.
  const Result missing = Run({"fit", "--tir-out"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err,
            "tirefit: fit: flag --tir-out needs a value: --tir-out=VALUE (see tirefit fit --help)\n");
  const Result invalid = Run({"fit", "--max-iterations=abc"});
  EXPECT_EQ(invalid.exit_code, 2);
  EXPECT_THAT(invalid.err, HasSubstr("invalid value 'abc' for --max-iterations (type int32)"));
  const Result unknown = Run({"fit", "--no-such-flag"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("unknown flag --no-such-flag"));
  // --no-seeding is no flag: seeding is not a boolean.
  EXPECT_THAT(Run({"fit", "--no-seeding"}).err, HasSubstr("unknown flag --no-seeding"));
}

TEST_F(CliTest, UnknownCommandExits2) {
  const Result result = Run({"frobnicate", "--data=x.csv"});
  EXPECT_EQ(result.exit_code, 2);
  // The first line names the command (the usage follows it).
  EXPECT_THAT(result.err, StartsWith("tirefit: unknown command 'frobnicate'\n"));
  EXPECT_TRUE(result.out.empty());
}

// ------------------------------------------------------------- usage errors

struct UsageError {
  const char* name;
  std::vector<std::string> args;
  const char* names;  // what the message must mention (usually the flag)
};

// Names the case in failure messages instead of dumping its bytes.
void PrintTo(const UsageError& value, std::ostream* os) { *os << value.name; }

class CliUsageTest : public CliTest, public ::testing::WithParamInterface<UsageError> {};

TEST_P(CliUsageTest, ExitsTwoWithOneLineNamingTheFlag) {
  std::vector<std::string> args = GetParam().args;
  const std::string json_path = Path("out.json");
  if (args[0] != "synth") args.push_back("--json=" + json_path);
  const Result result = Run(args);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, StartsWith("tirefit: "));
  EXPECT_THAT(result.err, HasSubstr(GetParam().names));
  ExpectOneLine(result.err);
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_TRUE(ListDir(dir_).empty());  // no report, no temp file
}

INSTANTIATE_TEST_SUITE_P(
    All, CliUsageTest,
    ::testing::Values(
        UsageError{"UnknownFlag", {"fit", "--frobnicate=1"}, "unknown flag --frobnicate"},
        // A typo gets the nearest flag of the command (issue 8).
        UsageError{"MisspeltFlag", {"fit", "--max-iteration=3"},
                   "unknown flag --max-iteration; did you mean --max-iterations?"},
        UsageError{"MisspeltFlagUnderscores", {"fit", "--lose=huber"}, "did you mean --loss?"},
        // An empty value would quietly mean the default (the bundled data).
        UsageError{"EmptyData", {"fit", "--data="}, "flag --data= has an empty value"},
        UsageError{"EmptyGrid", {"grid", "--grid="}, "flag --grid= has an empty value"},
        UsageError{"UnknownLoss", {"fit", "--loss=hubr", "--loss-scale=1"}, "--loss: 'hubr'"},
        UsageError{"LossWithoutScale", {"fit", "--loss=huber"}, "--loss-scale: required"},
        UsageError{"NegativeLossScale", {"compare", "--loss=cauchy", "--loss-scale=-2"},
                   "--loss-scale"},
        UsageError{"UnknownLossLayout", {"fit", "--loss-layout=rows"}, "--loss-layout: 'rows'"},
        UsageError{"LossInGrid", {"grid", "--loss=huber"}, "unknown flag --loss"},
        UsageError{"UnknownBinWeights", {"fit", "--bin-weights=max"}, "--bin-weights: 'max'"},
        UsageError{"ChannelWeightWithoutValue", {"fit", "--channel-weights=y"},
                   "--channel-weights: 'y' is not CHANNEL:WEIGHT"},
        UsageError{"ZeroChannelWeight", {"fit", "--channel-weights=y:0"}, "--channel-weights"},
        UsageError{"UnfittedChannelWeight", {"fit", "--channel-weights=fy:2"},
                   "--channel-weights: 'fy' is not a fitted channel (y)"},
        UsageError{"MissingWeightColumn", {"grid", "--weights=w"}, "--weights: "},
        UsageError{"WeightsWithPlan", {"fit", "--plan=p.json", "--weights=w"},
                   "--weights: not used with --plan"},
        UsageError{"FlagOfOtherSubcommand", {"grid", "--fix=A"}, "unknown flag --fix"},
        UsageError{"SynthFlagInFit", {"fit", "--seed=3"}, "unknown flag --seed"},
        UsageError{"BadIntValue", {"compare", "--threads=abc"}, "'abc' for --threads"},
        UsageError{"BadBoolValue", {"fit", "--bounds=maybe"}, "--bounds"},
        UsageError{"MissingValue", {"fit", "--threads"}, "--threads needs a value"},
        UsageError{"PositionalArgument", {"fit", "data.csv"}, "unexpected argument 'data.csv'"},
        UsageError{"UnknownModel", {"fit", "--model=nope"}, "--model: unknown model 'nope'"},
        UsageError{"ContourWithoutPlot", {"compare", "--contour=A,P"}, "--contour: needs --plot"},
        UsageError{"PlotWithPlan", {"fit", "--plan=plan.json", "--plot=."}, "--plot: not used"},
        UsageError{"ContourOneParameterTwice", {"compare", "--plot=/tmp", "--contour=A,A"},
                   "--contour: 'A,A': two different parameters"},
        UsageError{"ContourUnknownParameter", {"compare", "--plot=/tmp", "--contour=Q,P"},
                   "--contour: unknown parameter 'Q'"},
        UsageError{"GridHiBelowLo", {"grid", "--grid=A=2:1:0.1"}, "--grid A: "},
        UsageError{"GridUnknownParameter", {"grid", "--grid=Q=1:2:1"}, "--grid: "},
        UsageError{"GridNotARange", {"compare", "--grid=A=1:2"}, "--grid A: "},
        UsageError{"GridRequiredForPac89", {"grid", "--model=pac89-fx"}, "--grid: required"},
        // An axis of 10^10 values: refused, not an 80 GB allocation (the
        // cells, 10^10, are within the grid's 10^15).
        UsageError{"GridAxisTooLarge", {"grid", "--grid=A=1:1000000:0.0001"},
                   "--grid A: '1:1000000:0.0001' has more than 10^7 values"},
        UsageError{"CompareAxisTooLarge", {"compare", "--grid=A=1:1000000:0.0001,B=31,P=2.4"},
                   "--grid A: '1:1000000:0.0001' has more than 10^7 values"},
        UsageError{"UnscaledAxisTooLarge",
                   {"grid", "--model=magic-trick-unscaled", "--grid=P=1:20:0.000001"},
                   "--grid P: '1:20:0.000001' has more than 10^7 values"},
        UsageError{"ColumnsMalformed", {"fit", "--columns=x"}, "--columns: 'x'"},
        UsageError{"ColumnsUnknownVariable", {"compare", "--columns=q:fz"}, "--columns: "},
        UsageError{"ColumnsMappedTwice", {"fit", "--columns=x:a,x:b"}, "--columns: "},
        UsageError{"ColumnMissingFromData", {"fit", "--columns=x:kappa"}, "no column 'kappa'"},
        UsageError{"BadFormat", {"fit", "--format=xml"}, "--format: 'xml'"},
        UsageError{"BadStartValue", {"fit", "--start=A=abc"}, "--start A: "},
        UsageError{"StartOutsideBounds", {"fit", "--start=P=0.5"}, "start P = 0.5"},
        UsageError{"UnknownFix", {"fit", "--fix=Z"}, "--fix: "},
        UsageError{"FixEverything", {"fit", "--fix=A,B,P"}, "every parameter is fixed"},
        UsageError{"FreeAndFix", {"fit", "--free=A", "--fix=B"}, "--free and --fix"},
        UsageError{"UnknownFree", {"compare", "--free=Q*"},
                   "--free: 'Q*' is no group, parameter or pattern of magic-trick"},
        UsageError{"UnknownChannel", {"fit", "--channels=fx"},
                   "--channels: model magic-trick has no channel 'fx' (channels: y)"},
        UsageError{"ChannelTwice", {"grid", "--channels=y,y"}, "--channels: channel 'y' given twice"},
        UsageError{"BadSeeding", {"fit", "--seeding=maybe"}, "--seeding: 'maybe'"},
        UsageError{"BadLinearSolver", {"fit", "--linear_solver=lu"}, "--linear_solver: 'lu'"},
        UsageError{"BadCurvature", {"fit", "--curvature=newton"},
                   "--curvature: 'newton' is not full or gauss-newton"},
        UsageError{"ZeroIterations", {"fit", "--max_iterations=0"}, "--max_iterations"},
        UsageError{"NegativeThreads", {"grid", "--threads=-1"}, "--threads"},
        UsageError{"SynthWithoutOut", {"synth"}, "--out: required"},
        UsageError{"SynthBadParams", {"synth", "--out=-", "--params=Z=1"}, "--params: "},
        UsageError{"SynthBadRanges", {"synth", "--out=-", "--ranges=q=1"}, "--ranges: "},
        UsageError{"SynthBadRange", {"synth", "--out=-", "--ranges=x=1:0:1"}, "--ranges x: "},
        UsageError{"SynthNegativeNoise", {"synth", "--out=-", "--noise=-1"},
                   "tirefit: --noise: must be finite and >= 0"},
        UsageError{"SynthInfiniteNoise", {"synth", "--out=-", "--noise=inf"},
                   "tirefit: --noise: must be finite and >= 0"},
        // A coefficient of the other Magic Formula version is no selection
        // and no assignment.
        UsageError{"FreeOtherVersion", {"fit", "--tir=" + kMf61, "--free=LGAX"},
                   "tirefit: --free: LGAX is an MF 5.2 coefficient, which mf-6.1 does not use"},
        UsageError{"FixOtherVersion", {"compare", "--tir=" + kMf61, "--fix=PHY3", "--grid=PDX1=1"},
                   "tirefit: --fix: PHY3 is an MF 5.2 coefficient, which mf-6.1 does not use"},
        UsageError{"StartOtherVersion",
                   {"fit", "--tir=" + kMf52, "--columns=kappa:slip_ratio", "--free=Fx0",
                    "--start=PPY1=1"},
                   "tirefit: --start: PPY1 is an MF 6.1 coefficient, which mf-5.2 does not use"},
        // The stages give these.
        UsageError{"PlanWithColumns", {"fit", "--plan=p.json", "--columns=x:s"},
                   "tirefit: --columns: not used with --plan (each stage gives its \"columns\")"},
        UsageError{"PlanWithFix", {"fit", "--plan=p.json", "--fix=A"},
                   "tirefit: --fix: not used with --plan (each stage gives its \"free\")"}),
    [](const ::testing::TestParamInfo<UsageError>& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------- bad data

struct BadData {
  const char* name;
  const char* contents;  // nullptr: no file; "<dir>": a directory
  const char* location;  // after the path: ":3:5: " etc.
  const char* detail;
  const char* command;
};

// Names the case in failure messages instead of dumping its bytes.
void PrintTo(const BadData& value, std::ostream* os) { *os << value.name; }

class CliBadDataTest : public CliTest, public ::testing::WithParamInterface<BadData> {};

TEST_P(CliBadDataTest, ExitsTwoNamingFileAndLineAndWritesNoReport) {
  const BadData& bad = GetParam();
  const std::string data = Path("rig.csv");
  if (bad.contents != nullptr) {
    if (std::string(bad.contents) == "<dir>") {
      ASSERT_EQ(mkdir(data.c_str(), 0755), 0);
    } else {
      WriteFile(data, bad.contents);
    }
  }
  const std::string out_dir = Path("out");
  ASSERT_EQ(mkdir(out_dir.c_str(), 0755), 0);
  const std::string json_path = out_dir + "/report.json";
  const Result result = Run({bad.command, "--data=" + data, "--json=" + json_path});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, StartsWith("tirefit: " + std::string(bad.location[0] == 0 ? "" : data) +
                                     bad.location));
  EXPECT_THAT(result.err, HasSubstr(bad.detail));
  ExpectOneLine(result.err);
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_FALSE(Exists(json_path));
  EXPECT_TRUE(ListDir(out_dir).empty());
}

// Lines and columns by hand: line 1 is the header; "0.2,1000," is 9 bytes.
INSTANTIATE_TEST_SUITE_P(
    All, CliBadDataTest,
    ::testing::Values(
        BadData{"MissingFile", nullptr, ": ", "cannot open", "compare"},
        BadData{"Directory", "<dir>", ": ", "directory", "fit"},
        BadData{"EmptyFile", "", ":1:1: ", "empty", "compare"},
        BadData{"NonNumericCell", "slip_ratio,fz,fx\n0.1,1000,5\n0.2,abc,6\n", ":3:5: ",
                "column 'fz'", "compare"},
        BadData{"NaNCell", "slip_ratio,fz,fx\n0.1,1000,5\n0.2,1000,NaN\n", ":3:10: ",
                "not a plain decimal number", "fit"},
        BadData{"RaggedRow", "slip_ratio,fz,fx\n0.1,1000,5\n0.2,1000\n0.3,1000,7\n", ":3:9: ",
                "expected 3 cells", "grid"},
        BadData{"HeaderOnly", "slip_ratio,fz,fx\n", ":2:1: ", "no data rows", "compare"},
        BadData{"LoadOutsideRange", "slip_ratio,fz,fx\n0.1,1000,5\n0.2,-5,6\n0.3,1000,7\n",
                ":3: ", "fz = -5 is outside 0..1e+06 N", "compare"},
        BadData{"LoadTooLarge", "slip_ratio,fz,fx\n0.1,1000,5\n0.2,1000,6\n0.3,2e6,7\n",
                ":4: ", "column 'fz'", "fit"},
        BadData{"AllRowsSameSlip", "slip_ratio,fz,fx\n0.1,1000,5\n0.1,2000,6\n0.1,3000,7\n",
                ": ", "every row has the same x", "compare"},
        // No column for the fitted channel y (default column fx): the
        // objective names the channel, its default column and the columns
        // there are.
        BadData{"NoChannelColumn", "slip_ratio,fz,force\n0.1,1000,5\n0.2,1000,6\n0.3,1000,7\n",
                ": ", "no column for channel 'y', which the free parameters act on (default "
                "column 'fx'; columns: slip_ratio, fz, force; map one with --columns=y:COLUMN)",
                "fit"},
        // 2 rows cannot determine magic-trick's 3 parameters (fit.h); the
        // message is about the fit, not a line, and names the file only.
        BadData{"FewerRowsThanParameters", "slip_ratio,fz,fx\n0.1,1000,5\n0.2,1000,6\n", ": ",
                "2 rows cannot determine 3 free parameters", "fit"}),
    [](const ::testing::TestParamInfo<BadData>& info) { return std::string(info.param.name); });

// ---------------------------------------- data files: TTC, units, axes, stdin

// Lateral data of MFeval's MF 6.1 file, alpha -10..10 deg at three loads, in
// ISO-W SI (`csv`, from `tirefit eval`) and as a TTC run file in SAE axes
// with SA in degrees (SA = -alpha, FZ = -fz, FY = -fy, MZ = -mz: the signs
// of docs/data.md). The conversion on load is exact for these values
// ((-a) * (-b) == a * b), so both read as the same numbers.
class CliDataFileTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    std::string inputs = "alpha,fz\n";
    for (double load : {2000.0, 4000.0, 6000.0}) {
      for (int k = -20; k <= 20; ++k) {
        inputs += tirefit::FormatShortest(0.5 * k * (M_PI / 180.0)) + "," +
                  tirefit::FormatShortest(load) + "\n";
        degrees_.push_back(0.5 * k);
      }
    }
    WriteFile(Path("inputs.csv"), inputs);
    csv_ = Path("iso.csv");
    const Result eval =
        Run({"eval", "--tir=" + kMf61, "--data=" + Path("inputs.csv"), "--out=" + csv_});
    ASSERT_EQ(eval.exit_code, 0) << eval.err;
    tirefit::Dataset iso;
    ASSERT_TRUE(tirefit::ParseCsv(ReadFile(csv_), csv_, &iso).ok());
    std::string ttc = "synthetic run from MagicFormula61_Paramerters.tir\nSA\tFZ\tFY\tMZ\ndeg\tN\tN\tN-m\n";
    for (int64_t r = 0; r < iso.num_rows(); ++r) {
      auto minus = [&](const char* name) {
        return tirefit::FormatShortest(-iso.column(iso.FindColumn(name))[static_cast<size_t>(r)]);
      };
      ttc += tirefit::FormatShortest(-degrees_[static_cast<size_t>(r)]) + " " + minus("fz") + " " +
             minus("fy") + " " + minus("mz") + "\n";
    }
    ttc_ = Path("run.dat");
    WriteFile(ttc_, ttc);
  }

  std::vector<double> degrees_;
  std::string csv_;
  std::string ttc_;
};

TEST_F(CliDataFileTest, ATtcFileFitsTheSameCurveAsTheEquivalentIsoCsv) {
  const std::vector<std::string> fit = {"fit", "--tir=" + kMf61, "--free=PDY1,PKY1",
                                        "--seeding=none", "--start=PDY1=0.9,PKY1=-16"};
  std::vector<std::string> on_csv = fit, on_ttc = fit;
  on_csv.push_back("--data=" + csv_);
  on_ttc.push_back("--data=" + ttc_);
  const Json iso = RunJson(on_csv);
  const Json sae = RunJson(on_ttc);
  EXPECT_EQ(sae["params"], iso["params"]);
  EXPECT_EQ(sae["chi2"], iso["chi2"]);
  // Every report states the axes and units it read.
  EXPECT_EQ(iso["data"]["format"], "CSV");
  EXPECT_EQ(iso["data"]["axes"], "iso");
  EXPECT_EQ(iso["data"]["units"], Json::object());
  EXPECT_EQ(sae["data"]["format"], "TTC");
  EXPECT_EQ(sae["data"]["axes"], "sae");
  EXPECT_EQ(sae["data"]["units"], Json({{"FZ", "N"}, {"SA", "deg"}, {"FY", "N"}, {"MZ", "N-m"}}));
  const Result console = Run(on_ttc);
  EXPECT_THAT(console.out, HasSubstr("\ndata: TTC, SAE -> ISO-W; FZ N, SA deg, FY N, MZ N-m\n"));
}

TEST_F(CliDataFileTest, ColumnsOverrideTheTtcChannelsAndUnitsTheFilesUnits) {
  // The Magic Trick fitted to Fy(SA) of the TTC file, as the issue has it.
  const Json trick = RunJson({"fit", "--model=magic-trick", "--columns=x:SA,fz:FZ,y:FY",
                              "--data=" + ttc_, "--seeding=none"});
  EXPECT_EQ(trick["data"]["units"]["SA"], "deg");
  // --units over the file's: SA read in rad makes the first row's 10 (deg)
  // 10 rad, -10 rad in ISO-W, which the MF's range refuses.
  const Result result = Run({"fit", "--tir=" + kMf61, "--free=PDY1", "--data=" + ttc_,
                             "--units=SA:rad"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, StartsWith("tirefit: " + ttc_ + ":4: column 'SA': alpha = -10 rad (from 10 rad in SAE axes) is outside"));
  ExpectOneLine(result.err);
}

TEST_F(CliDataFileTest, CsvInOtherUnitsAndSaeAxesReadsAsTheIsoSiFile) {
  // The ISO-W SI CSV rewritten in SAE axes, ';'-separated, with loads in kN
  // and a comment: --axes=sae --units=fz:kN make it the same data.
  tirefit::Dataset iso;
  ASSERT_TRUE(tirefit::ParseCsv(ReadFile(csv_), csv_, &iso).ok());
  std::string text = "# rig 3, lateral sweep\nalpha;fz;fy\n";
  for (int64_t r = 0; r < iso.num_rows(); ++r) {
    auto value = [&](const char* name) { return iso.column(iso.FindColumn(name))[static_cast<size_t>(r)]; };
    text += tirefit::FormatShortest(-value("alpha")) + ";" + tirefit::FormatShortest(-value("fz") / 1000) +
            ";" + tirefit::FormatShortest(-value("fy")) + "\n";
  }
  WriteFile(Path("sae.csv"), text);
  const std::vector<std::string> fit = {"fit", "--tir=" + kMf61, "--free=PDY1,PKY1", "--seeding=none"};
  std::vector<std::string> on_iso = fit, on_sae = fit;
  on_iso.push_back("--data=" + csv_);
  on_sae.insert(on_sae.end(), {"--data=" + Path("sae.csv"), "--axes=sae", "--units=fz:kN"});
  const Json a = RunJson(on_iso);
  const Json b = RunJson(on_sae);
  // kN -> N multiplies by 1000 after the division above: equal to round-off.
  for (const auto& [name, value] : a["params"].items()) {
    EXPECT_NEAR(b["params"][name].get<double>(), value.get<double>(), 1e-9 * std::abs(value.get<double>()))
        << name;
  }
  EXPECT_EQ(b["data"]["axes"], "sae");
  EXPECT_EQ(b["data"]["units"], Json({{"fz", "kN"}}));
}

TEST_F(CliDataFileTest, DataFromStandardInput) {
  const Json from_file = RunJson({"fit", "--tir=" + kMf61, "--free=PDY1", "--seeding=none",
                                  "--data=" + ttc_});
  const std::string json_path = Path("stdin.json");
  const Result result = Run({"fit", "--tir=" + kMf61, "--free=PDY1", "--seeding=none", "--data=-",
                             "--data-format=ttc", "--json=" + json_path},
                            ttc_);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Json from_stdin = Json::parse(ReadFile(json_path));
  EXPECT_EQ(from_stdin["params"], from_file["params"]);
  EXPECT_EQ(from_stdin["data"]["path"], "<stdin>");
  // Without --data-format standard input is sniffed: the CSV's second line
  // names no TTC channels, so it reads as CSV.
  const Result eval = Run({"eval", "--tir=" + kMf61, "--data=-", "--out=-"}, csv_);
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_THAT(eval.out, StartsWith("alpha,fz,fx,fy,mz,fx_model,fy_model,mz_model\n"));
}

TEST_F(CliDataFileTest, BadDataFileFlagsExitTwoNamingTheFlag) {
  const struct {
    std::vector<std::string> flags;
    const char* message;
  } cases[] = {
      {{"--data-format=xlsx"}, "tirefit: --data-format: 'xlsx' is not auto, csv, ttc or mat\n"},
      {{"--delimiter=|"}, "tirefit: --delimiter: '|' is not ',', ';' or tab\n"},
      {{"--axes=nasa"}, "tirefit: --axes: 'nasa' is not iso or sae\n"},
      {{"--units=SA"}, "tirefit: --units: 'SA' is not COLUMN:UNIT\n"},
      {{"--units=Q:N"}, "tirefit: --units: no column 'Q' in "},
      {{"--units=SA:furlong"}, "tirefit: --units: unknown unit 'furlong' for column 'SA'"},
      {{"--units=SA:N"}, "tirefit: --units: column 'SA': unit 'N' is a force, but alpha is an angle (rad)\n"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"fit", "--tir=" + kMf61, "--free=PDY1", "--data=" + ttc_};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    const Result result = Run(args);
    EXPECT_EQ(result.exit_code, 2) << c.flags[0];
    EXPECT_THAT(result.err, StartsWith(c.message)) << c.flags[0];
    ExpectOneLine(result.err);
  }
}

// Hostile TTC files: one line naming the file and line, exit 2, no output.
struct BadTtcFile {
  const char* name;
  std::string contents;
  const char* location;  // after the path
  const char* detail;
};

void PrintTo(const BadTtcFile& value, std::ostream* os) { *os << value.name; }

class CliBadTtcTest : public CliTest, public ::testing::WithParamInterface<BadTtcFile> {};

TEST_P(CliBadTtcTest, ExitsTwoNamingFileAndLineAndWritesNothing) {
  const BadTtcFile& bad = GetParam();
  const std::string data = Path("run.dat");
  WriteFile(data, bad.contents);
  const std::string out_dir = Path("out");
  ASSERT_EQ(mkdir(out_dir.c_str(), 0755), 0);
  const Result result = Run({"fit", "--tir=" + kMf61, "--free=PDY1,PKY1,PEY1", "--data=" + data,
                             "--json=" + out_dir + "/report.json", "--tir-out=" + out_dir + "/fitted.tir"});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, StartsWith("tirefit: " + data + bad.location));
  EXPECT_THAT(result.err, HasSubstr(bad.detail));
  ExpectOneLine(result.err);
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_TRUE(ListDir(out_dir).empty());
}

// Line 1 the title, 2 the channels, 3 the units, 4 the first row.
const char kTtcTitle[] = "Run 9\n";
INSTANTIATE_TEST_SUITE_P(
    All, CliBadTtcTest,
    ::testing::Values(
        BadTtcFile{"NoUnitsLine", std::string(kTtcTitle) + "SA FZ FY\n1 -1000 50\n2 -1000 90\n",
                   ":3:1: ", "no units line"},
        BadTtcFile{"UnknownUnit", std::string(kTtcTitle) + "SA FZ FY\ndeg N newtonz\n1 -1000 50\n",
                   ":3:7: ", "column 'FY': unknown unit 'newtonz' for fy (units of a force: N,"},
        BadTtcFile{"RaggedRow", std::string(kTtcTitle) + "SA FZ FY\ndeg N N\n1 -1000 50\n2 -1000\n",
                   ":5:8: ", "expected 3 cells, found 2"},
        BadTtcFile{"NonNumericRow", std::string(kTtcTitle) + "SA FZ FY\ndeg N N\n1 -1000 5O\n",
                   ":4:9: ", "column 'FY': not a plain decimal number: '5O'"},
        BadTtcFile{"ChannelLineLongerThanRows",
                   std::string(kTtcTitle) + "SA FZ FY MZ\ndeg N N N-m\n1 -1000 50\n", ":4:11: ",
                   "expected 4 cells, found 3"},
        BadTtcFile{"OnlyHeaders", std::string(kTtcTitle) + "SA FZ FY\ndeg N N\n", ":4:1: ",
                   "no data rows after the units line"},
        BadTtcFile{"SlipAngleBeyond90Degrees",
                   std::string(kTtcTitle) + "SA FZ FY\ndeg N N\n1 -1000 50\n-95 -1000 50\n", ":5: ",
                   "column 'SA': alpha = 1.6580627893946132 rad (from -95 deg in SAE axes) is outside"},
        BadTtcFile{"LoadOfTheWrongSign",
                   std::string(kTtcTitle) + "SA FZ FY\ndeg lbf N\n1 -200 50\n1 250 50\n", ":5: ",
                   "column 'FZ': fz = -1112.055403815125 N (from 250 lbf in SAE axes) is outside 0..1e+06 N"},
        BadTtcFile{"FewerRowsThanFreeParameters",
                   std::string(kTtcTitle) + "SA FZ FY\ndeg N N\n1 -1000 50\n2 -1000 90\n", ": ",
                   "2 rows cannot determine 3 free parameters"}),
    [](const ::testing::TestParamInfo<BadTtcFile>& info) { return std::string(info.param.name); });

// -------------------------------------------------------------------- synth

TEST_F(CliTest, SynthReproducesTheBundledFileByteForByte) {
  const std::string out = Path("ferrari.csv");
  const Result result = Run({"synth", "--out=" + out});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "tirefit: wrote 336 rows to " + out + "\n");
  const std::string bundled = ReadFile(kBundled);
  ASSERT_FALSE(bundled.empty());
  EXPECT_TRUE(ReadFile(out) == bundled) << "synth output differs from " << kBundled;
  // No temporary file beside it.
  EXPECT_EQ(ListDir(dir_), (std::vector<std::string>{"ferrari.csv"}));
  // '-' writes the same bytes to stdout.
  const Result to_stdout = Run({"synth", "--out=-"});
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_TRUE(to_stdout.out == bundled);
}

// The lines of a CSV text with the last cell of each removed.
std::vector<std::string> InputPart(const std::string& csv) {
  std::vector<std::string> lines;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line.substr(0, line.rfind(',')));
  return lines;
}

TEST_F(CliTest, SynthNoiseIsDeterministicInTheSeed) {
  const auto synth = [&](const std::string& seed) {
    const Result result = Run({"synth", "--out=-", "--noise=20", "--seed=" + seed});
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return result.out;
  };
  const std::string a = synth("7");
  const std::string b = synth("7");
  const std::string c = synth("8");
  const std::string bundled = ReadFile(kBundled);
  EXPECT_TRUE(a == b) << "same seed, different bytes";
  EXPECT_FALSE(a == c) << "different seeds, same bytes";
  EXPECT_FALSE(a == bundled) << "noise changed nothing";
  // Noise touches only the output column: header, slips and loads stay.
  EXPECT_EQ(InputPart(a), InputPart(bundled));
  EXPECT_EQ(InputPart(c), InputPart(bundled));
}

TEST_F(CliTest, FitOnNoisySynthDataRecoversFerrariSet) {
  // Ferrari data plus Gaussian noise of sigma 20 N (seed 42): the fit must
  // land near Genta's set, and its RMS error near the noise it was given.
  const std::string data = Path("noisy.csv");
  const Result synth = Run({"synth", "--out=" + data, "--noise=20", "--seed=42"});
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  const Json json = RunJson({"fit", "--data=" + data, "--model=pac89-fx",
                             "--fix=b1,b3,b5,b6,b7,b9,b10",
                             "--start=b0=1.5,b2=1600,b4=200,b8=-8"});
  ASSERT_EQ(json["converged"], true);
  const Json& p = json["params"];
  EXPECT_LT(RelativeError(p["b0"].get<double>(), 1.65), 0.01);
  EXPECT_LT(RelativeError(p["b2"].get<double>(), 1688.0), 0.005);
  EXPECT_LT(RelativeError(p["b4"].get<double>(), 229.0), 0.02);
  EXPECT_LT(RelativeError(p["b8"].get<double>(), -10.0), 0.05);
  // Fixed coefficients stay at their start (Genta's 0).
  EXPECT_EQ(p["b1"].get<double>(), 0.0);
  EXPECT_EQ(p["b10"].get<double>(), 0.0);
  // 336 residuals, 4 free parameters: rms ~ 20 * sqrt(332/336) ~ 19.9 N.
  EXPECT_GT(json["rms"].get<double>(), 17.0);
  EXPECT_LT(json["rms"].get<double>(), 23.0);
}

// ---------------------------------------------------------------------- fit

TEST_F(CliTest, Pac89FitRecoversFerrariSetOnBundledData) {
  // The bundled data are the Ferrari Pac89 curve itself, so from a start off
  // by 5-20 % the fit must return Genta's b0 = 1.65, b2 = 1688, b4 = 229,
  // b8 = -10 to round-off.
  const Json json = RunJson({"fit", "--model=pac89-fx", "--fix=b1,b3,b5,b6,b7,b9,b10",
                             "--start=b0=1.5,b2=1600,b4=200,b8=-8"});
  EXPECT_EQ(json["model"], "pac89-fx");
  EXPECT_EQ(json["converged"], true);
  EXPECT_EQ(json["free_parameters"], 4);
  const Json& p = json["params"];
  EXPECT_LT(RelativeError(p["b0"].get<double>(), 1.65), 1e-6);
  EXPECT_LT(RelativeError(p["b2"].get<double>(), 1688.0), 1e-6);
  EXPECT_LT(RelativeError(p["b4"].get<double>(), 229.0), 1e-6);
  EXPECT_LT(RelativeError(p["b8"].get<double>(), -10.0), 1e-6);
  for (const char* fixed : {"b1", "b3", "b5", "b6", "b7", "b9", "b10"}) {
    EXPECT_EQ(p[fixed].get<double>(), 0.0) << fixed;
  }
  // A perfect fit: chi-square far below one newton squared.
  EXPECT_LT(json["chi2"].get<double>(), 1e-6);
}

TEST_F(CliTest, FitThatDoesNotConvergeExitsOne) {
  // One Levenberg-Marquardt iteration from (10, 30, 2.5) cannot meet the
  // 1e-15 tolerances of fit.h (without seeding, which would start the full
  // fit from an optimum already found on the subsample).
  const Json json = RunJson({"fit", "--max_iterations=1", "--seeding=none"}, /*expected_exit=*/1);
  EXPECT_EQ(json["converged"], false);
  EXPECT_EQ(json["termination"], "NO_CONVERGENCE");
  EXPECT_EQ(json["iterations"], 1);
  const Result result = Run({"fit", "--max_iterations=1", "--seeding=none"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.err, StartsWith("tirefit: the fit did not converge: NO_CONVERGENCE"));
  ExpectOneLine(result.err);
  // The report is still printed.
  EXPECT_THAT(result.out, HasSubstr("no (NO_CONVERGENCE)"));
}

TEST_F(CliTest, JsonOfAPathThatIsNotUtf8) {
  // File names are bytes; JSON is UTF-8. The report must not throw (it did:
  // nlohmann's type_error 316 escaped and aborted the process).
  const std::string path = dir_ + "/\xff-rig.csv";
  std::ifstream bundled(std::string(TIREFIT_DATASETS_DIR) + "/beckman-ferrari-fx.csv");
  std::ofstream(path) << bundled.rdbuf();
  const Result result = Run({"fit", "--data=" + path, "--format=json"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  const Json json = Json::parse(result.out);
  EXPECT_EQ(json["data"]["path"].get<std::string>(), dir_ + "/\xEF\xBF\xBD-rig.csv");
}

TEST_F(CliTest, NonFiniteStartExitsOneInOneLine) {
  // b2 = 0 makes D = 0 and B = BCD/(C·D) infinite: the Pac89 model is NaN at
  // every row. Ceres' screenful of glog warnings about it must not reach the
  // user; tirefit's own one-line error does. (Seeding would start the fit
  // from another candidate, the data's estimate or a grid cell: without it
  // the fit starts here.)
  const Result result =
      Run({"fit", "--model=pac89-fx", "--start=b2=0", "--nobounds", "--seeding=none"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.err, StartsWith("tirefit: fit: the model is not finite at the start values"));
  ExpectOneLine(result.err);
  EXPECT_EQ(result.out, "");
}

TEST_F(CliTest, RemappedColumnsReadTheSameData) {
  // The bundled file with renamed columns, read through --columns, gives the
  // same fit as the original.
  std::string csv = ReadFile(kBundled);
  ASSERT_THAT(csv, StartsWith("slip_ratio,fz,fx\n"));
  csv.replace(0, std::string("slip_ratio,fz,fx").size(), "kappa,load,force");
  const std::string data = Path("renamed.csv");
  WriteFile(data, csv);
  const Result renamed = Run({"grid", "--format=csv", "--data=" + data,
                              "--columns=x:kappa,fz:load,y:force"});
  const Result original = Run({"grid", "--format=csv"});
  ASSERT_EQ(renamed.exit_code, 0) << renamed.err;
  ASSERT_EQ(original.exit_code, 0) << original.err;
  // All but the wall-time line agree.
  ASSERT_NE(original.out.find("\nseconds,"), std::string::npos) << original.out;
  EXPECT_EQ(renamed.out.substr(0, renamed.out.find("\nseconds,")),
            original.out.substr(0, original.out.find("\nseconds,")));
}

TEST_F(CliTest, FreeSelectsWhatFixLeavesFree) {
  // --free=b0,b2,b4,b8 is --fix of the other seven: the same fit, bit for
  // bit, of the Ferrari data.
  const std::vector<std::string> common = {"fit", "--model=pac89-fx",
                                           "--start=b0=1.5,b2=1600,b4=200,b8=-8"};
  std::vector<std::string> with_free = common, with_fix = common;
  with_free.push_back("--free=b0,b2,b4,b8");
  with_fix.push_back("--fix=b1,b3,b5,b6,b7,b9,b10");
  const Json free = RunJson(with_free);
  const Json fix = RunJson(with_fix);
  EXPECT_EQ(free["free_parameters"], 4);
  EXPECT_EQ(free["params"], fix["params"]);
  EXPECT_EQ(free["chi2"], fix["chi2"]);
  EXPECT_LT(RelativeError(free["params"]["b2"].get<double>(), 1688.0), 1e-6);
}

// ------------------------------------------------------------ Magic Formula

class CliMagicFormulaTest : public CliTest {
 protected:
  // Lateral data from MFeval's MF 6.1 file: 4 loads x 51 slip angles, noise
  // 5 N (the data of the Magic Formula examples in docs/cli.md).
  std::string Lateral(const std::string& tir = kMf61, const std::string& seed = "3") {
    return Synth("lateral-" + seed + ".csv",
                 {"--tir=" + tir, "--ranges=fz=2000:8000:2000,alpha=-0.25:0.25:0.01",
                  "--noise=5", "--seed=" + seed});
  }
};

TEST_F(CliMagicFormulaTest, OutputsAreWrittenAllOrNothing) {
  const std::string lateral = Lateral();
  const std::string tir = Path("fitted.tir");
  // A Fy0 fit from the Pacejka book's defaults converges (the last run
  // shows it), so --tir-out is due.
  const std::vector<std::string> fit = {"fit", "--tir=" + kPacejkaBook, "--data=" + lateral,
                                        "--free=Fy0", "--tir-out=" + tir};
  // --json cannot be written: neither is the .tir.
  std::vector<std::string> bad_json = fit;
  bad_json.push_back("--json=" + Path("missing/report.json"));
  Result result = Run(bad_json);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(result.err, "tirefit: " + Path("missing/report.json") +
                            ": cannot create a temporary file beside it: No such file or directory\n");
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_FALSE(Exists(tir));
  // Nor when --json names a directory, which only the rename would find.
  ASSERT_EQ(mkdir(Path("folder").c_str(), 0755), 0);
  std::vector<std::string> folder_json = fit;
  folder_json.push_back("--json=" + Path("folder"));
  result = Run(folder_json);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(result.err, "tirefit: " + Path("folder") + ": is a directory, not a file\n");
  EXPECT_FALSE(Exists(tir));
  // Both, when both can be.
  const Json json = RunJson(fit);
  EXPECT_EQ(json["converged"], true);
  EXPECT_TRUE(Exists(tir));
  std::vector<std::string> names = ListDir(dir_);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"fitted.tir", "folder", "lateral-3.csv",
                                             "report.json"}));  // no temporary left
}

TEST_F(CliMagicFormulaTest, ATirOutThatIsNotWrittenIsSaidSo) {
  const std::string tir = Path("fitted.tir");
  const Result result = Run({"fit", "--tir=" + kPacejkaBook, "--data=" + Lateral(), "--free=Fy0",
                             "--seeding=none", "--max-iterations=1", "--tir-out=" + tir});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.err, StartsWith("tirefit: the fit did not converge: NO_CONVERGENCE: "));
  EXPECT_THAT(result.err,
              EndsWith("\ntirefit: --tir-out: " + tir + " not written: the fit did not converge\n"));
  EXPECT_FALSE(Exists(tir));
}

TEST_F(CliMagicFormulaTest, GridFitsTheChannelsOfTheSearchedParameters) {
  // PDY1 and PKY1 act on fy: the data's fx (every kappa 0) is not fitted,
  // as a fit's channels follow --free.
  const Json json = RunJson({"grid", "--tir=" + kPacejkaBook, "--data=" + Lateral(),
                             "--grid=PDY1=0.8:1.2:0.05,PKY1=-60:-10:5"});
  EXPECT_EQ(json["cells"], 99);
  ASSERT_TRUE(json["channels"].is_object());
  EXPECT_EQ(json["channels"].size(), 1u) << json["channels"].dump();
  EXPECT_TRUE(json["channels"].contains("fy"));
}

TEST_F(CliMagicFormulaTest, StandardErrorsNeverVanishSilently) {
  // Aligning-moment data of the Pacejka book's tire fitted from MFeval's
  // file: QEZ1 ends where the trail curvature Et is clamped to 1, so its
  // column of J vanishes at the result. The other five keep their standard
  // errors (they all lost them when one diagonal entry of JᵀJ was 0).
  const std::string data = Lateral(kPacejkaBook, "1");
  const std::vector<std::string> free = {"QBZ1", "QCZ1", "QDZ1", "QDZ2", "QEZ1", "QHZ1"};
  const std::vector<std::string> fit = {"fit", "--tir=" + kMf61, "--data=" + data,
                                        "--free=QBZ1,QCZ1,QDZ1,QDZ2,QEZ1,QHZ1", "--channels=mz",
                                        "--seeding=none"};
  const Json json = RunJson(fit);
  ASSERT_TRUE(json.contains("standard_errors")) << json.dump();
  std::map<std::string, std::string> unidentifiable;
  for (const Json& u : json["unidentifiable"]) unidentifiable[u["name"]] = u["reason"];
  for (const std::string& name : free) {
    const Json& error = json["standard_errors"][name];
    EXPECT_TRUE(error.is_number() != (unidentifiable.count(name) == 1)) << name;
  }
  EXPECT_EQ(unidentifiable["QEZ1"],
            "no sensitivity at the fitted values (its column of J vanishes there)");
  EXPECT_EQ(unidentifiable.size(), 1u);
  // The moment's unit squared, in parentheses.
  EXPECT_THAT(Run(fit).out, HasSubstr("\n  chi-square [(N*m)^2]    "));
}

TEST_F(CliMagicFormulaTest, HeldAndFixedParametersAreMarkedApart) {
  // PDY3 (camber) is freed with Fy0 but the data hold one camber: held.
  const Result mf = Run({"fit", "--tir=" + kPacejkaBook, "--data=" + Lateral(), "--free=Fy0"});
  EXPECT_EQ(mf.exit_code, 0) << mf.err;
  EXPECT_THAT(mf.out, HasSubstr("\n  PDY3                    0 (held: no sensitivity)\n"));
  EXPECT_THAT(mf.out, Not(HasSubstr("(fixed)")));
  // P is held because the user fixed it.
  const Result trick = Run({"fit", "--fix=P", "--seeding=none"});
  EXPECT_EQ(trick.exit_code, 0) << trick.err;
  EXPECT_THAT(trick.out, HasSubstr("\n  P                       2.5 (fixed)\n"));
  EXPECT_THAT(trick.out, Not(HasSubstr("held")));
}

TEST_F(CliMagicFormulaTest, CoefficientsOfTheOtherVersionAreNeitherMissingNorShown) {
  // PacejkaBook_Defaults.tir (MF 6.1) has every MF 6.1 coefficient; it
  // lacks only MF 5.2's LGAX, LGAY, LGAZ and PHY3, which MF 6.1 does not use.
  const Result info = Run({"info", "--tir=" + kPacejkaBook});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_THAT(info.out, HasSubstr("\nNot in the file (0): none\n"));
  EXPECT_THAT(info.out, Not(HasSubstr("LGAX")));
  const Json json = Json::parse(Run({"info", "--tir=" + kPacejkaBook, "--format=json"}).out);
  EXPECT_EQ(json["defaulted"], Json::array());
  // MFeval's MF 6.1 file has 132 numeric entries that are no coefficient;
  // 17 of them are constants the model reads (FITTYP, FNOMIN,
  // UNLOADED_RADIUS, NOMPRES, INFLPRES, LONGVL, VXLOW and the ten range
  // limits), so 115 are unused.
  EXPECT_THAT(Run({"info", "--tir=" + kMf61}).out,
              HasSubstr("\nEntries tirefit's model does not use (kept as they are when writing): "
                        "115\n"));
  // A dimensionless constant has no unit after it.
  EXPECT_THAT(info.out, HasSubstr("\n  KPUMIN = -1.5\n"));
  // A fit of every coefficient (no --free) neither frees nor shows them.
  const Json fit = RunJson({"fit", "--tir=" + kMf61, "--data=" + Lateral(), "--channels=fy",
                            "--seeding=none"});
  EXPECT_FALSE(fit["params"].contains("LGAX"));
  for (const Json& u : fit["unidentifiable"]) {
    for (const char* other : {"LGAX", "LGAY", "LGAZ", "PHY3"}) EXPECT_NE(u["name"], other);
  }
}

TEST_F(CliMagicFormulaTest, EvalAndSynthNoteWhatTheRowsLackOrExceed) {
  // The bundled data have fz and slip_ratio only: kappa is 0 (dimensionless:
  // no unit) unless mapped, and 21 loads lie below the file's FZMIN.
  const Result eval = Run({"eval", "--tir=" + kPacejkaBook, "--data=" + kBundled,
                           "--out=" + Path("ev.csv")});
  EXPECT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_THAT(eval.err, StartsWith("tirefit: note: kappa: no column 'kappa' in the data; 0 on "
                                   "every row\ntirefit: note: alpha: no column 'alpha' in the "
                                   "data; 0 rad on every row\n"));
  EXPECT_THAT(eval.err, HasSubstr("\ntirefit: note: fz: 21 rows outside the model's valid "
                                  "range, clamped to it\n"));
  EXPECT_THAT(eval.err, EndsWith("\ntirefit: wrote 336 rows to " + Path("ev.csv") + "\n"));
  // FSAE_Defaults.tir has FZMAX = 2000: the three rows at 3000 N.
  const Result synth =
      Run({"synth", "--tir=" + std::string(TIREFIT_TEST_DATA_DIR) + "/tir/FSAE_Defaults.tir",
           "--ranges=fz=1000:3000:1000,alpha=-0.1:0.1:0.1", "--out=-"});
  EXPECT_EQ(synth.exit_code, 0) << synth.err;
  EXPECT_EQ(synth.err, "tirefit: note: fz: 3 rows outside the model's valid range, clamped to it\n");
}

// ------------------------------------------------------ robust, weighted fits

// Beckman's Magic Trick at his (A, B, P) = (9.625, 31, 2.375) on 61 slips
// -0.3..0.3 x 5 loads 2000..6000 N, exact but for every 20th row (16 rows,
// 5 %) moved 3000 N away from zero; column w weighs those rows 0.5.
std::string OutlierCsv(const std::string& path) {
  std::string csv = "slip_ratio,fz,fx,w\n";
  int row = 0;
  for (int load = 2000; load <= 6000; load += 1000) {
    for (int k = 0; k <= 60; ++k, ++row) {
      const double x = -0.3 + 0.01 * k;
      double y = 31.0 * x * load / (1.0 + std::pow(std::abs(9.625 * x), 2.375));
      if (row % 20 == 0) y += std::copysign(3000.0, y);
      char line[128];
      std::snprintf(line, sizeof(line), "%.17g,%d,%.17g,%s\n", x, load, y, row % 20 == 0 ? "0.5" : "1");
      csv += line;
    }
  }
  WriteFile(path, csv);
  return path;
}

TEST_F(CliTest, HuberFitReportsItsLossAndWeightsAndRecoversTheTruth) {
  const std::string data = OutlierCsv(Path("outliers.csv"));
  // fit's JSON holds the fit's fields at the top level.
  const Json robust = RunJson({"fit", "--data=" + data, "--loss=huber", "--loss-scale=50",
                               "--weights=w", "--bin-weights=equal", "--seeding=none"});
  const Json& loss = robust["loss"];
  EXPECT_EQ(loss["kind"], "huber");
  EXPECT_EQ(loss["scale"], 50.0);
  EXPECT_EQ(loss["layout"], "reweighted");
  EXPECT_EQ(loss["downweighted"], 16);  // the outliers, and only they
  EXPECT_GT(loss["solves"].get<int>(), 1);
  EXPECT_EQ(robust["weights"]["column"], "w");
  EXPECT_EQ(robust["weights"]["bins"], "equal");
  EXPECT_LT(RelativeError(robust["params"]["B"].get<double>(), 31.0), 2e-3);
  EXPECT_LT(RelativeError(robust["params"]["A"].get<double>(), 9.625), 2e-3);
  // Least squares is pulled off by the outliers (B by some 3 %).
  const Json plain = RunJson({"fit", "--data=" + data, "--seeding=none"});
  EXPECT_GT(RelativeError(plain["params"]["B"].get<double>(), 31.0), 0.01);
  EXPECT_EQ(plain["loss"]["kind"], "none");
  EXPECT_TRUE(plain["weights"]["column"].is_null());
  const Result console = Run({"fit", "--data=" + data, "--loss=cauchy", "--loss-scale=50",
                              "--channel-weights=y:2"});
  EXPECT_EQ(console.exit_code, 0) << console.err;
  EXPECT_THAT(console.out, HasSubstr("Loss: cauchy, scale 50 (reweighted, "));
  EXPECT_THAT(console.out, HasSubstr("16 of 305 rows beyond the scale, down-weighted"));
  EXPECT_THAT(console.out, HasSubstr("Weights: y x2"));
  // compare's grid searches chi-square, a robust fit does not lower it.
  const Result compared = Run({"compare", "--data=" + data, "--loss=huber", "--loss-scale=50"});
  EXPECT_EQ(compared.exit_code, 0) << compared.err;
  EXPECT_THAT(compared.out, HasSubstr("Ceres minimised the huber cost, not chi-square"));
  EXPECT_THAT(compared.out, Not(HasSubstr("Ceres lowers chi-square")));
}

TEST_F(CliTest, ARobustFitThatDoesNotConvergeExits1) {
  const std::string data = OutlierCsv(Path("outliers.csv"));
  for (const char* layout : {"--loss-layout=reweighted", "--loss-layout=per-row-loss"}) {
    const Result result = Run({"fit", "--data=" + data, "--loss=cauchy", "--loss-scale=50", layout,
                               "--max-iterations=1", "--seeding=none"});
    EXPECT_EQ(result.exit_code, 1) << layout << ": " << result.err;
    EXPECT_THAT(result.err, HasSubstr("the fit did not converge")) << layout;
  }
}

// --------------------------------------------------------------- reports

TEST_F(CliTest, AConstantChannelHasNoRSquared) {
  const std::string data = Path("constant.csv");
  WriteFile(data, "slip_ratio,fz,fx\n-0.1,1000,5\n0,1000,5\n0.1,1000,5\n0.2,2000,5\n-0.2,2000,5\n");
  const Result result = Run({"fit", "--data=" + data, "--seeding=none"});
  EXPECT_THAT(result.out, HasSubstr("\n  R^2                     n/a\n"));
  EXPECT_THAT(result.out,
              HasSubstr("\nWarning: every measured value of y is the same: R^2 is undefined\n"));
  EXPECT_THAT(result.out, Not(HasSubstr("nan")));
  const Json json = RunJson({"fit", "--data=" + data, "--seeding=none"});
  EXPECT_TRUE(json["r2"].is_null());
}

TEST_F(CliTest, ANonFiniteStartIsAFailedCandidateWhenSeeding) {
  // The start of NonFiniteStartExitsOneInOneLine, seeded: the fit goes on
  // from another candidate and succeeds; the start's chi-square is shown
  // as not finite, never as nan or inf.
  const std::vector<std::string> fit = {"fit", "--model=pac89-fx", "--start=b2=0", "--nobounds"};
  const Result result = Run(fit);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("\n    start       chi2 not finite  -> not finite  0 iterations "
                                    "(not converged)\n"));
  EXPECT_THAT(result.out, Not(HasSubstr("nan")));
  EXPECT_THAT(result.out, Not(HasSubstr(" inf")));
  const Json json = RunJson(fit);
  EXPECT_EQ(json["converged"], true);
  EXPECT_TRUE(json["seeding"]["candidates"][0]["start_chi2"].is_null());
  EXPECT_NE(json["seeding"]["winner"], "start");
}

TEST_F(CliTest, ReportsHaveNoEmptyCsvLinesNorTrailingBlanks) {
  const Result grid = Run({"grid"});
  ASSERT_EQ(grid.exit_code, 0) << grid.err;
  EXPECT_THAT(grid.out, Not(HasSubstr(" \n")));
  const Result fit_csv = Run({"fit", "--format=csv"});
  EXPECT_THAT(fit_csv.out, Not(HasSubstr("\ncells,")));
  EXPECT_THAT(fit_csv.out, Not(HasSubstr("\nevaluations,")));
  const Result grid_csv = Run({"grid", "--format=csv"});
  EXPECT_THAT(grid_csv.out, Not(HasSubstr("\niterations,")));
  EXPECT_THAT(grid_csv.out, Not(HasSubstr("\nconverged,")));
  EXPECT_THAT(grid_csv.out, HasSubstr("\ncells,81\n"));
}

// -------------------------------------------------------------------- plans

class CliPlanTest : public CliTest {
 protected:
  // Writes a plan of `stages` (JSON objects) to dir_/plan.json.
  std::string Plan(const std::string& stages) {
    const std::string path = Path("plan.json");
    WriteFile(path, "{\"stages\": [" + stages + "]}");
    return path;
  }
  // The Magic Trick on the bundled data: A and B, then P.
  static std::string TwoStages(const std::string& second = "") {
    return "{\"free\": \"A,B\", \"data\": \"" + kBundled + "\"}, {\"name\": \"load\", \"free\": "
           "\"P\", \"data\": \"" + kBundled + "\"" + second + "}";
  }
};

TEST_F(CliPlanTest, ThePlanIsCheckedWholeBeforeAnyStageIsFitted) {
  // Stage 1 cannot converge in one iteration; were it fitted first, the run
  // would end there with exit 1. Stage 2's data are found missing first.
  const std::string plan = Plan("{\"free\": \"A,B\", \"data\": \"" + kBundled +
                                "\"}, {\"name\": \"load\", \"free\": \"P\", \"data\": \"missing.csv\"}");
  const Result missing = Run({"fit", "--plan=" + plan, "--max-iterations=1", "--seeding=none"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "tirefit: " + plan + ": stage 2 'load': " + Path("missing.csv") +
                             ": cannot open: No such file or directory\n");
  EXPECT_TRUE(missing.out.empty()) << missing.out;
  // So is a start outside the bounds of a later stage's free parameter...
  Plan(TwoStages());
  const Result outside = Run({"fit", "--plan=" + plan, "--start=P=0.9"});
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_EQ(outside.err, "tirefit: " + plan + ": stage 2 'load': fit: start P = 0.9 is outside "
                         "its bounds 1..20 (fit without bounds to allow it)\n");
  // ...which --nobounds allows in every stage.
  const Json json = RunJson({"fit", "--plan=" + plan, "--start=P=0.9", "--nobounds"});
  EXPECT_EQ(json["stages_run"], 2);
}

TEST_F(CliPlanTest, StageErrorsNameThePlanKey) {
  const std::string bundled = "\"data\": \"" + kBundled + "\"";
  const struct {
    std::string stage;
    std::string message;
  } cases[] = {
      {"{\"free\": \"A\", \"channels\": \"fq\", " + bundled + "}",
       "stage 1: \"channels\": model magic-trick has no channel 'fq' (channels: y)"},
      {"{\"free\": \"A\", \"columns\": \"q:fz\", " + bundled + "}",
       "stage 1: \"columns\": model magic-trick has no variable 'q'"},
      {"{\"name\": \"a\", \"free\": \"A\", \"columns\": \"y:force\", " + bundled + "}",
       "stage 1 'a': " + kBundled + ": no column 'force' for variable 'y'"},
      {"{\"free\": \"Q*\", " + bundled + "}",
       "stage 1: \"free\": 'Q*' is no group, parameter or pattern of magic-trick"}};
  for (const auto& bad : cases) {
    const std::string plan = Plan(bad.stage);
    const Result result = Run({"fit", "--plan=" + plan});
    EXPECT_EQ(result.exit_code, 2) << bad.stage;
    EXPECT_THAT(result.err, StartsWith("tirefit: " + plan + ": " + bad.message)) << bad.stage;
    EXPECT_THAT(result.err, Not(HasSubstr("--"))) << result.err;
    ExpectOneLine(result.err);
  }
  // JSON syntax: the plan's line and column, and what is wrong, in words.
  const std::string plan = Path("plan.json");
  WriteFile(plan, "{\"stages\": [{\"free\": \"A\", }]}");
  EXPECT_EQ(Run({"fit", "--plan=" + plan}).err,
            "tirefit: " + plan + ":1:27: not JSON: syntax error while parsing object key - "
            "unexpected '}'; expected string literal\n");
}

TEST_F(CliPlanTest, AStoppedPlanSaysHowFarItGot) {
  const std::string plan = Plan(TwoStages());
  const std::vector<std::string> fit = {"fit", "--plan=" + plan, "--max-iterations=1",
                                        "--seeding=none"};
  const Result result = Run(fit);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.out, StartsWith("==== stage 1/2: stage 1 (free: A,B)\n"));
  EXPECT_THAT(result.out, EndsWith("\n==== plan stopped after stage 1/2: 'stage 1' did not "
                                   "converge; stage 2 was not run\n"));
  EXPECT_THAT(result.err, StartsWith("tirefit: stage 'stage 1' did not converge: NO_CONVERGENCE"));
  EXPECT_THAT(result.err, EndsWith(" (plan stopped: 1 of 2 stages ran)\n"));
  const Json json = RunJson(fit, 1);
  EXPECT_EQ(json["converged"], false);
  EXPECT_EQ(json["stages_in_plan"], 2);
  EXPECT_EQ(json["stages_run"], 1);
  EXPECT_EQ(json["stages"].size(), 1u);
  EXPECT_FALSE(json.contains("model_source"));  // a built-in model, as in a single fit
}

TEST_F(CliPlanTest, SeedingAndBoundsFlagsAreEveryStagesDefault) {
  const std::string plan = Plan(TwoStages(", \"seeding\": \"default\""));
  const Json json = RunJson({"fit", "--plan=" + plan, "--seeding=none"});
  ASSERT_EQ(json["stages"].size(), 2u);
  EXPECT_EQ(json["stages"][0]["report"]["seeding"]["mode"], "none");     // the flag's
  EXPECT_EQ(json["stages"][1]["report"]["seeding"]["mode"], "default");  // its own
}

TEST_F(CliPlanTest, CsvIsOneCsvWithAStageColumn) {
  const std::string plan =
      Plan("{\"name\": \"A, then B\", \"free\": \"A,B\", \"data\": \"" + kBundled +
           "\"}, {\"name\": \"load\", \"free\": \"P\", \"data\": \"" + kBundled + "\"}");
  const Result result = Run({"fit", "--plan=" + plan, "--format=csv"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, StartsWith("stage,quantity,fit\n\"A, then B\",A,"));
  EXPECT_THAT(result.out, Not(HasSubstr("====")));
  std::istringstream lines(result.out);
  std::string line;
  int load_lines = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("load,", 0) != 0) continue;
    ++load_lines;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;
  }
  EXPECT_GT(load_lines, 5);
  EXPECT_THAT(result.out, HasSubstr("\nload,converged,1\n"));
}

TEST_F(CliPlanTest, StagesCarryTheNotesAndWarningsOfASingleFit) {
  // Loads in kN: the warning, per stage's data.
  std::string csv = ReadFile(kBundled);
  std::istringstream in(csv);
  std::string line, kn = "slip_ratio,fz,fx\n";
  std::getline(in, line);
  while (std::getline(in, line)) {
    const size_t a = line.find(','), b = line.find(',', a + 1);
    kn += line.substr(0, a) + "," + std::to_string(std::stod(line.substr(a + 1, b - a - 1)) / 1000.0) +
          line.substr(b) + "\n";
  }
  const std::string kn_path = Path("kn.csv");
  WriteFile(kn_path, kn);
  const std::string plan = Plan("{\"free\": \"A,B,P\", \"data\": \"kn.csv\"}");
  const Result result = Run({"fit", "--plan=" + plan, "--seeding=none"});
  EXPECT_THAT(result.err, HasSubstr("tirefit: warning: " + kn_path +
                                    ": every load is below 50 N; loads are read in N (are these "
                                    "kN?)\n"));
  // Inputs the stage's data lack: the notes, in the console and the JSON.
  Synth("lateral.csv", {"--tir=" + kMf61, "--ranges=fz=2000:8000:2000,alpha=-0.2:0.2:0.02",
                        "--columns=kappa:k,gamma:g,vx:v,p:pressure"});
  Plan("{\"free\": \"PCY1,PDY1,PKY1\", \"data\": \"lateral.csv\", \"seeding\": \"none\"}");
  const std::vector<std::string> fit = {"fit", "--tir=" + kMf61, "--plan=" + plan};
  EXPECT_THAT(Run(fit).out, HasSubstr("\nNote: kappa: no column 'kappa' in the data; 0 on every row"));
  const Json json = RunJson(fit);
  const Json& notes = json["stages"][0]["report"]["notes"];
  ASSERT_EQ(notes.size(), 4u) << notes.dump();
  EXPECT_EQ(notes[3], "p: no column 'p' in the data; 260000 Pa on every row");
}


// ------------------------------------------------------ residuals and plots

// The figures --plot draws (plots.h, RenderFigures), each as .svg and .png.
std::vector<std::string> FigureFiles(const std::vector<std::string>& names) {
  std::vector<std::string> files;
  for (const std::string& name : names) {
    files.push_back(name + ".png");
    files.push_back(name + ".svg");
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> SortedListDir(const std::string& dir) {
  std::vector<std::string> names = ListDir(dir);
  std::sort(names.begin(), names.end());
  return names;
}

// Each figure is a real SVG (an XML document whose root is <svg>) or PNG
// (its 8-byte signature), and holds a drawing, not an empty page: PLplot's
// empty 960 x 720 page is some 1 kB as SVG, 3 kB as PNG.
void ExpectFigures(const std::string& dir) {
  for (const std::string& name : ListDir(dir)) {
    const std::string contents = ReadFile(dir + "/" + name);
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".svg") == 0) {
      EXPECT_THAT(contents, StartsWith("<?xml")) << name;
      // The first element after the prolog (<?xml ...?>, <!DOCTYPE ...>).
      size_t root = 0;
      while ((root = contents.find('<', root + 1)) != std::string::npos &&
             (contents[root + 1] == '!' || contents[root + 1] == '?')) {
      }
      EXPECT_EQ(contents.compare(root, 5, "<svg\n"), 0) << name << ": root is not <svg";
      EXPECT_THAT(contents, EndsWith("</svg>\n")) << name;
    } else {
      EXPECT_EQ(contents.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
    }
    EXPECT_GT(contents.size(), 20000u) << name;
  }
}

TEST_F(CliTest, ComparePlotsCurvesResidualsAndTheChiSquareMap) {
  const std::string figures = Path("figures");
  ASSERT_EQ(mkdir(figures.c_str(), 0755), 0);
  const Result result = Run({"compare", "--plot=" + figures});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(SortedListDir(figures),
            FigureFiles({"chi2-A-P", "y-residuals-vs-fz", "y-residuals-vs-x", "y-vs-x"}));
  ExpectFigures(figures);
}

TEST_F(CliTest, FitOfAMagicFormulaPlotsEachChannelAgainstItsSlipWithoutAMap) {
  const std::string data = Synth("lateral.csv", {"--tir=" + kMf61,
                                                 "--ranges=fz=2000:8000:2000,alpha=-0.2:0.2:0.02"});
  const std::string figures = Path("figures");
  ASSERT_EQ(mkdir(figures.c_str(), 0755), 0);
  const Result result = Run({"fit", "--tir=" + kMf61, "--free=PCY1,PDY1,PKY1", "--data=" + data,
                             "--seeding=none", "--plot=" + figures});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(SortedListDir(figures),
            FigureFiles({"fy-residuals-vs-alpha", "fy-residuals-vs-fz", "fy-vs-alpha"}));
  ExpectFigures(figures);
}

// Residuals hand-checked against the fit's own parameters: y_fit is the
// Magic Trick B·x·Fz/(1 + |A·x|^P) at the JSON's A, B, P; y_residual is
// y - y_fit exactly (shortest round-trip text); one line per data row.
TEST_F(CliTest, ResidualsHoldEveryRowItsFitAndMeasuredMinusFit) {
  const std::string residuals = Path("residuals.csv");
  const Json json = RunJson({"compare", "--residuals=" + residuals});
  const double a = json["fit"]["params"]["A"];
  const double b = json["fit"]["params"]["B"];
  const double p = json["fit"]["params"]["P"];
  std::istringstream in(ReadFile(residuals));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "line,group,x,fz,y,y_fit,y_residual");
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    ASSERT_EQ(cells.size(), 7u) << line;
    EXPECT_EQ(cells[0], rows + 2);  // the bundled file's line
    const double x = cells[2], fz = cells[3];
    const double expected = b * x * fz / (1.0 + std::pow(std::abs(a * x), p));
    EXPECT_NEAR(cells[5], expected, 1e-9 * std::max(1.0, std::abs(expected))) << line;
    EXPECT_EQ(cells[6], cells[4] - cells[5]) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 336);
}

TEST_F(CliTest, PlotIntoWhatIsNoWritableDirectoryWritesNothing) {
  WriteFile(Path("file"), "x");
  for (const std::string& target : {Path("missing"), Path("file"), std::string("/proc")}) {
    const Result result = Run({"compare", "--plot=" + target, "--json=" + Path("report.json"),
                               "--residuals=" + Path("residuals.csv")});
    EXPECT_EQ(result.exit_code, 2) << target << ": " << result.err;
    EXPECT_THAT(result.err, StartsWith("tirefit: --plot: " + target)) << target;
    ExpectOneLine(result.err);
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_EQ(ListDir(dir_), std::vector<std::string>{"file"}) << target;
  }
}

// The grid's best cell on its edge: Beckman's optimum A = 9.525 lies above
// A = 9:9.5:0.25, so the best cell takes A = 9.5, the axis' last value.
TEST_F(CliTest, GridAndCompareSayAnOptimumOnTheGridsEdgeMayLieOutside) {
  const std::string grid = "--grid=A=9:9.5:0.25,B=30.5:31.5:0.125,P=2.25:2.5:0.125";
  const std::string warning =
      "the grid's best cell lies on its edge in A = 9.5: the optimum may lie outside the grid";
  for (const char* command : {"grid", "compare"}) {
    const Result result = Run({command, grid});
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_THAT(result.out, HasSubstr("Warning: " + warning)) << command;
    const Json json = RunJson({command, grid});
    EXPECT_THAT(json["warnings"].dump(), HasSubstr(warning)) << command;
  }
}

}  // namespace
