// The real tirefit binary on MATLAB .mat run files (docs/data.md, "MATLAB
// .mat run files"; --data-format in docs/cli.md).
//
// Where the expected values come from: the .mat files are the bundled TTC
// run (datasets/mf61-rig-run.dat) written with matio channel by channel
// with the .dat's units (tests/mat_writer.h), so a fit on either must
// report the same parameters to the bit; the messages are those of
// lib/src/io/mat_file.cc, each one line, exit 2 (bad input).

#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_runner.h"
#include "mat_writer.h"
#include "tirefit/io/data_file.h"

namespace tirefit::testing {
namespace {


const std::string kRigRun = std::string(TIREFIT_DATASETS_DIR) + "/mf61-rig-run.dat";
const std::string kMf61 = std::string(TIREFIT_DATASETS_DIR) + "/MagicFormula61_Paramerters.tir";

class CliMatTest : public CliFixture {
 protected:
  std::string WriteRigRun(const std::string& name, const Form& form) const {
    Dataset run;
    const Status status = ReadDataFile(kRigRun, DataFileOptions(), &run);
    EXPECT_TRUE(status.ok()) << status.message();
    const std::string path = Path(name);
    WriteRigRunAsMat(run, path, form);
    return path;
  }

  nlohmann::json FitLateral(const std::string& data, std::vector<std::string> flags = {}) const {
    std::vector<std::string> args = {"fit", "--tir=" + kMf61, "--data=" + data,
                                     "--where=ET:30..,SR:0..0", "--free=Fy0"};
    args.insert(args.end(), flags.begin(), flags.end());
    return RunJson(args);
  }
};

TEST_F(CliMatTest, TheRunAsAMatFitsTheSameParametersAsTheDat) {
  const nlohmann::json dat = FitLateral(kRigRun);
  ASSERT_TRUE(dat.contains("params")) << dat.dump();
  for (const Form& form : kForms) {
    SCOPED_TRACE(form.name);
    const std::string path = WriteRigRun(std::string(form.name) + ".mat", form);
    const nlohmann::json mat = FitLateral(path);
    EXPECT_EQ(mat["params"], dat["params"]);
    EXPECT_EQ(mat["chi2"], dat["chi2"]);
    EXPECT_EQ(mat["data"]["format"], "MAT");
    EXPECT_EQ(mat["data"]["axes"], "sae");
    EXPECT_EQ(mat["data"]["units"], dat["data"]["units"]);
    EXPECT_EQ(mat["data"]["rows"], dat["data"]["rows"]);
  }
}

TEST_F(CliMatTest, FormatByFlagOrHeaderAndUnitsByFlag) {
  const std::string path = WriteRigRun("run.bin", kForms[1]);
  // No .mat extension: the header says what it is; --data-format=mat too.
  EXPECT_EQ(FitLateral(path)["data"]["format"], "MAT");
  EXPECT_EQ(FitLateral(path, {"--data-format=mat"})["data"]["format"], "MAT");
  // --units over channel.units.
  const nlohmann::json kilo = FitLateral(path, {"--units=FY:kN"});
  EXPECT_EQ(kilo["data"]["units"]["FY"], "kN");
}

TEST_F(CliMatTest, BadMatFilesExitTwoInOneLineWithNoOutput) {
  const std::string whole = WriteRigRun("whole.mat", kForms[0]);
  const std::string cut = Path("cut.mat");
  WriteFile(cut, ReadFile(whole).substr(0, 5000));
  const std::string text = Path("text.mat");
  WriteFile(text, "SA,FZ\n1,2\n");
  const struct {
    std::vector<std::string> flags;
    std::string input;
    std::string message;
  } cases[] = {
      {{"--data=" + cut}, "/dev/null",
       "tirefit: " + cut + ": truncated: the variable at byte 128 needs 54056 bytes, the file has "
                           "4872 more\n"},
      {{"--data=" + text}, "/dev/null",
       "tirefit: " + text + ": not a MATLAB .mat file that can be read (no MAT 5, 7 or 7.3 header, "
                            "or a damaged one)\n"},
      {{"--data=-"}, whole,
       "tirefit: <stdin>: a MATLAB .mat file is read from its path (matio opens files by name), not "
       "from standard input or memory\n"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"fit", "--tir=" + kMf61, "--free=Fy0", "--tir-out=" + Path("out.tir")};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    const Result result = Run(args, c.input);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_EQ(result.err, c.message);
    ExpectOneLine(result.err);
    EXPECT_FALSE(Exists(Path("out.tir")));
  }
}

TEST_F(CliMatTest, ANanInAChannelIsRefusedAtItsRowNotFitted) {
  // A .mat channel can hold NaN, which no text file can: every FY value is
  // NaN here, so the first row the fit keeps (--where) is refused, exit 2,
  // in one line naming the file, the row and the column.
  Dataset run;
  ASSERT_TRUE(ReadDataFile(kRigRun, DataFileOptions(), &run).ok());
  Dataset damaged;
  for (int j = 0; j < run.num_columns(); ++j) {
    std::vector<double> values = run.column(j);
    if (run.column_names()[static_cast<size_t>(j)] == "FY") {
      values.assign(values.size(), std::numeric_limits<double>::quiet_NaN());
    }
    ASSERT_TRUE(damaged.AddColumn(run.column_names()[static_cast<size_t>(j)], values).ok());
    damaged.SetUnit(j, run.unit(j), run.unit_origin(j));
  }
  const std::string path = Path("nan.mat");
  WriteRigRunAsMat(damaged, path, kForms[0]);
  const Result result = Run({"fit", "--tir=" + kMf61, "--data=" + path, "--where=ET:30..,SR:0..0",
                             "--free=Fy0", "--json=" + Path("fit.json")});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, ::testing::StartsWith("tirefit: " + path + ":"));
  EXPECT_THAT(result.err, ::testing::HasSubstr(": column 'FY': fy = nan N (from nan N in SAE axes) is not a finite number\n"));
  ExpectOneLine(result.err);
  EXPECT_FALSE(Exists(Path("fit.json")));
}

}  // namespace
}  // namespace tirefit::testing
