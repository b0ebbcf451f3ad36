// Tests of the data-file readers: units (tirefit/io/units.h), TTC run files
// (tirefit/io/ttc_file.h), ReadDataFile (tirefit/io/data_file.h), and the
// conversion to SI and ISO-W that MakeTireData does with what they read.
//
// Where the expected values come from:
//  - Unit factors: the definitions of the units (NIST SP 811): the
//    pound-force is 0.45359237 kg x 9.80665 m/s^2 = 4.4482216152605 N, the
//    foot 0.3048 m, the inch 0.0254 m, the mile 1609.344 m, a degree pi/180
//    rad, a km/h 1/3.6 m/s.
//  - Signs: docs/data.md. SAE (x forward, y right, z down) is ISO-W (x
//    forward, y left, z up) turned 180 degrees about x: y and z components
//    of forces and moments flip (Fy, Fz, My, Mz), x components do not (Fx,
//    Mx); the slip angle, a rotation about z, flips; the camber, a rotation
//    about x, and the slip ratio, a ratio of speeds along x, do not.
//  - Lines and columns: counted by hand in the texts (line 1 the title, 2 the
//    channels, 3 the units, 4 the first row; columns 1-based bytes).

#include "tirefit/io/data_file.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tirefit/data/tire_data.h"
#include "tirefit/io/ttc_file.h"
#include "tirefit/io/units.h"
#include "tirefit/models/magic_formula_file.h"
#include "tirefit/models/model.h"
#include "tirefit/solve/fit.h"
#include "tirefit/solve/objective.h"
#include "tirefit/solve/parameter_spec.h"
#include "util/numbers.h"

namespace tirefit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kMf61 = std::string(TIREFIT_TEST_DATA_DIR) + "/tir/MagicFormula61_Paramerters.tir";

// A TTC run file as Calspan writes them (tab-separated headers, a unit with
// a space), 21 channels, two rows.
const char kTtcHeader[] =
    "Run 12 Hoosier 43075 16x7.5-10 R25B\n"
    "ET\tV\tN\tSA\tIA\tRL\tRE\tP\tFX\tFY\tFZ\tMX\tMZ\tNFX\tNFY\tRST\tTSTI\tTSTC\tTSTO\tAMBTMP\tSR\n"
    "s\tkph\trpm\tdeg\tdeg\tcm\tcm\tkPa\tN\tN\tN\tN-m\tN-m\tunitless\tunitless\tdeg C\tdeg C\t"
    "deg C\tdeg C\tdeg C\tSAE\n";
const char kTtcRows[] =
    "0.010 40.21 552.1 -3.5 1.0 20.1 20.4 83.2 12.5 1500.0 -1100.0 -20.0 -35.0 0.01 1.36 "
    "31.2 50.1 51.3 49.9 25.0 -0.002\n"
    "  0.020\t40.19 552.0 -3.4 1.0 20.1 20.4 83.1 13.0 1490.5 -1102.5 -19.5 -34.0 0.01 1.35 "
    "31.2 50.2 51.3 49.9 25.0 -0.001  \n";

Dataset ParseTtcOk(const std::string& text, const std::string& source = "run.dat") {
  Dataset dataset;
  const Status status = ParseTtc(text, source, &dataset);
  EXPECT_TRUE(status.ok()) << status.message();
  return dataset;
}

std::unique_ptr<MagicFormulaFile> Mf61() {
  auto file = std::make_unique<MagicFormulaFile>();
  const Status status = ReadMagicFormulaFile(kMf61, file.get());
  EXPECT_TRUE(status.ok()) << status.message();
  return file;
}

// ------------------------------------------------------------------- units

TEST(UnitsTest, FactorsToSiFromTheUnitsDefinitions) {
  const double lbf = 0.45359237 * 9.80665;
  const struct {
    const char* spelling;
    Dimension dimension;
    double to_si;
  } cases[] = {
      {"deg", Dimension::kAngle, M_PI / 180.0},   {"rad", Dimension::kAngle, 1.0},
      {"%", Dimension::kDimensionless, 0.01},     {"SAE", Dimension::kDimensionless, 1.0},
      {"none", Dimension::kDimensionless, 1.0},   {"-", Dimension::kDimensionless, 1.0},
      {"1", Dimension::kDimensionless, 1.0},      {"N", Dimension::kForce, 1.0},
      {"kN", Dimension::kForce, 1000.0},          {"lbf", Dimension::kForce, lbf},
      {"lb", Dimension::kForce, lbf},             {"N-m", Dimension::kMoment, 1.0},
      {"Nm", Dimension::kMoment, 1.0},            {"N*m", Dimension::kMoment, 1.0},
      {"N.m", Dimension::kMoment, 1.0},           {"ft-lb", Dimension::kMoment, lbf * 0.3048},
      {"lbf-ft", Dimension::kMoment, lbf * 0.3048}, {"Pa", Dimension::kPressure, 1.0},
      {"kPa", Dimension::kPressure, 1000.0},      {"bar", Dimension::kPressure, 1e5},
      {"psi", Dimension::kPressure, lbf / (0.0254 * 0.0254)},
      {"m/s", Dimension::kSpeed, 1.0},            {"km/h", Dimension::kSpeed, 1 / 3.6},
      {"kph", Dimension::kSpeed, 1 / 3.6},        {"mph", Dimension::kSpeed, 0.44704},
      {"s", Dimension::kTime, 1.0},
  };
  for (const auto& c : cases) {
    Unit unit;
    ASSERT_TRUE(FindUnit(c.spelling, &unit)) << c.spelling;
    EXPECT_EQ(unit.dimension, c.dimension) << c.spelling;
    EXPECT_DOUBLE_EQ(unit.to_si, c.to_si) << c.spelling;
  }
  // Published round values: 1 psi = 6894.757 Pa, 1 lbf = 4.448222 N,
  // 1 ft-lbf = 1.355818 N m (NIST SP 811, appendix B).
  Unit unit;
  ASSERT_TRUE(FindUnit("psi", &unit));
  EXPECT_NEAR(unit.to_si, 6894.757, 1e-3);
  ASSERT_TRUE(FindUnit("ft-lb", &unit));
  EXPECT_NEAR(unit.to_si, 1.355818, 1e-6);
}

TEST(UnitsTest, SpellingsIgnoreCaseAndBlanksButNotMeaning) {
  Unit unit;
  EXPECT_TRUE(FindUnit(" KPH ", &unit));
  EXPECT_EQ(unit.dimension, Dimension::kSpeed);
  EXPECT_TRUE(FindUnit("DEG", &unit));
  EXPECT_FALSE(FindUnit("deg C", &unit));  // a temperature: not converted
  EXPECT_FALSE(FindUnit("furlong", &unit));
  EXPECT_FALSE(FindUnit("", &unit));
}

TEST(UnitsTest, EveryBuiltInModelVariableHasADimension) {
  for (const std::string& name : ModelNames()) {
    const ModelInfo& info = FindModel(name)->info();
    for (const auto* list : {&info.inputs, &info.channels}) {
      for (const VariableInfo& variable : *list) {
        Dimension dimension;
        EXPECT_TRUE(DimensionOfSiUnit(variable.unit, &dimension)) << name << " " << variable.name;
      }
    }
  }
  Dimension dimension;
  EXPECT_FALSE(DimensionOfSiUnit("deg", &dimension));  // not SI
  EXPECT_TRUE(UnitFits(Dimension::kAngle, Dimension::kDimensionless));
  EXPECT_FALSE(UnitFits(Dimension::kDimensionless, Dimension::kAngle));
  EXPECT_FALSE(UnitFits(Dimension::kForce, Dimension::kAngle));
}

// --------------------------------------------------------------------- TTC

TEST(TtcFileTest, ReadsChannelsUnitsAndRows) {
  const Dataset d = ParseTtcOk(std::string(kTtcHeader) + kTtcRows);
  ASSERT_EQ(d.num_columns(), 21);
  EXPECT_EQ(d.num_rows(), 2);
  EXPECT_EQ(d.column_names()[3], "SA");
  EXPECT_EQ(d.column_names()[20], "SR");
  EXPECT_EQ(d.unit(3), "deg");
  EXPECT_EQ(d.unit(15), "deg C");  // a tab-separated unit keeps its space
  EXPECT_EQ(d.unit(20), "SAE");
  // "s\tkph\trpm\t" is 10 bytes: SA's unit starts in column 11.
  EXPECT_EQ(d.unit_origin(3), "run.dat:3:11");
  EXPECT_EQ(d.column(d.FindColumn("FZ")), (std::vector<double>{-1100.0, -1102.5}));
  EXPECT_EQ(d.column(d.FindColumn("SR")), (std::vector<double>{-0.002, -0.001}));
  EXPECT_EQ(d.axes(), Axes::kSae);
  EXPECT_EQ(d.format(), "TTC");
  EXPECT_EQ(d.first_line(), 4);
  EXPECT_EQ(d.RowLocation(1), "run.dat:5");
  EXPECT_EQ(d.variable_columns().at("alpha"), "SA");
  EXPECT_EQ(d.variable_columns().at("fz"), "FZ");
}

TEST(TtcFileTest, BlankSeparatedHeadersAndFewerChannels) {
  const Dataset d = ParseTtcOk("title\nSA  FZ FY\ndeg N   lbf\r\n-1 -1000 20\r\n1 -1000 -20\r\n");
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"SA", "FZ", "FY"}));
  EXPECT_EQ(d.unit(2), "lbf");
  EXPECT_EQ(d.unit_origin(2), "run.dat:3:9");
  EXPECT_EQ(d.column(2), (std::vector<double>{20.0, -20.0}));
}

TEST(TtcFileTest, TrailingTabsOnTheHeaderLinesAreNoChannels) {
  const Dataset d = ParseTtcOk("t\nSA\tFZ\t\nrad\tN\t\n0.1 -900\n");
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"SA", "FZ"}));
}

TEST(TtcFileTest, LooksLikeTtcFromTheChannelLine) {
  EXPECT_TRUE(LooksLikeTtc(std::string(kTtcHeader) + kTtcRows));
  EXPECT_FALSE(LooksLikeTtc("slip_ratio,fz,fx\n0.1,1000,5\n"));
  EXPECT_FALSE(LooksLikeTtc("ET FZ\n"));  // the channels must be line 2
}

struct BadTtc {
  const char* name;
  std::string text;
  const char* prefix;  // "run.dat:line:column: "
  const char* detail;
};

void PrintTo(const BadTtc& value, std::ostream* os) { *os << value.name; }

class BadTtcTest : public ::testing::TestWithParam<BadTtc> {};

TEST_P(BadTtcTest, IsRefusedNamingFileLineAndColumn) {
  const BadTtc& bad = GetParam();
  Dataset dataset;
  const Status status = ParseTtc(bad.text, "run.dat", &dataset);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput) << status.message();
  EXPECT_THAT(status.message(), StartsWith(bad.prefix));
  EXPECT_THAT(status.message(), HasSubstr(bad.detail));
  EXPECT_EQ(status.message().find('\n'), std::string::npos);
  EXPECT_EQ(dataset.num_columns(), 0);
}

// A reader that keeps only SA checks every other cell as strictly: the same
// refusal, at the same line and column (DataFileOptions::columns).
TEST_P(BadTtcTest, IsRefusedTheSameWhenOnlyOneColumnIsKept) {
  const BadTtc& bad = GetParam();
  Dataset full;
  const Status expected = ParseTtc(bad.text, "run.dat", &full);
  DataFileOptions options;
  options.format = DataFormat::kTtc;
  options.columns = {"SA"};
  Dataset dataset;
  const Status status = ParseDataFile(bad.text, "run.dat", options, &dataset);
  EXPECT_EQ(status.code(), expected.code());
  EXPECT_EQ(status.message(), expected.message());
  EXPECT_EQ(dataset.num_columns(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Hostile, BadTtcTest,
    ::testing::Values(
        BadTtc{"Empty", "", "run.dat:1:1: ", "empty"},
        BadTtc{"TitleOnly", "Run 1\n", "run.dat:2:1: ", "no channel line"},
        BadTtc{"NoUnitsLine", "Run 1\nSA FZ\n-1 -1000\n1 -1000\n", "run.dat:3:1: ",
               "no units line"},
        BadTtc{"BlankUnitsLine", "Run 1\nSA FZ\n\n-1 -1000\n", "run.dat:3:1: ", "no units line"},
        BadTtc{"OnlyHeaders", "Run 1\nSA FZ\ndeg N\n", "run.dat:4:1: ",
               "no data rows after the units line"},
        BadTtc{"FewerUnitsThanChannels", "Run 1\nSA FZ FY\ndeg N\n1 2 3\n", "run.dat:3:5: ",
               "2 units for 3 channels"},
        BadTtc{"MoreUnitsThanChannels", "Run 1\nSA FZ\ndeg N N\n1 2\n", "run.dat:3:7: ",
               "3 units for 2 channels"},
        BadTtc{"ChannelLineLongerThanRows", "Run 1\nSA FZ FY\ndeg N N\n-1 -1000\n",
               "run.dat:4:9: ", "expected 3 cells, found 2"},
        BadTtc{"RaggedRow", "Run 1\nSA FZ\ndeg N\n-1 -1000\n-2 -1000 5\n", "run.dat:5:10: ",
               "found more"},
        BadTtc{"NonNumericRow", "Run 1\nSA FZ\ndeg N\n-1 -1000\n-2 -1e3x\n", "run.dat:5:4: ",
               "column 'FZ': not a plain decimal number: '-1e3x'"},
        BadTtc{"NaNRow", "Run 1\nSA FZ\ndeg N\nnan -1000\n", "run.dat:4:1: ",
               "column 'SA': not a plain decimal number"},
        BadTtc{"BlankLineBetweenRows", "Run 1\nSA FZ\ndeg N\n1 2\n\n3 4\n", "run.dat:5:1: ",
               "blank line"},
        BadTtc{"DuplicatedChannel", "Run 1\nSA FZ SA\ndeg N deg\n1 2 3\n", "run.dat:2:7: ",
               "duplicated column name 'SA'"},
        BadTtc{"NumbersForChannels", "Run 1\n1 2\n3 4\n5 6\n", "run.dat:2:1: ",
               "holds numbers, not channel names"},
        BadTtc{"ControlByte", std::string("Run 1\nSA FZ\ndeg N\n1 \x01\n", 22), "run.dat:4:3: ",
               "binary data"},
        // Cells a reader that only checks a column must still tell apart
        // from numbers: beyond the largest double, an exponent without
        // digits, a lone sign or point, a number run into a letter.
        BadTtc{"OverflowInASecondColumn", "Run 1\nSA FZ\ndeg N\n1 2\n1 1e400\n", "run.dat:5:3: ",
               "column 'FZ': number out of the range of a double: '1e400'"},
        BadTtc{"LongOverflowInASecondColumn",
               "Run 1\nSA FZ\ndeg N\n1 " + std::string(320, '9') + "\n", "run.dat:4:3: ",
               "column 'FZ': number out of the range of a double"},
        BadTtc{"ExponentWithoutDigits", "Run 1\nSA FZ\ndeg N\n1 2e\n", "run.dat:4:3: ",
               "column 'FZ': not a plain decimal number: '2e'"},
        BadTtc{"LoneSign", "Run 1\nSA FZ\ndeg N\n1 -\n", "run.dat:4:3: ",
               "column 'FZ': not a plain decimal number: '-'"},
        BadTtc{"LonePoint", "Run 1\nSA FZ\ndeg N\n1 .\n", "run.dat:4:3: ",
               "column 'FZ': not a plain decimal number: '.'"},
        BadTtc{"NumberRunIntoALetter", "Run 1\nSA FZ\ndeg N\n1 2.5x\n", "run.dat:4:3: ",
               "column 'FZ': not a plain decimal number: '2.5x'"}),
    [](const ::testing::TestParamInfo<BadTtc>& info) { return std::string(info.param.name); });

// --------------------------------------------------------------- data file

TEST(DataFileTest, FormatFromTheExtensionTheContentOrTheOption) {
  const std::string ttc = std::string(kTtcHeader) + kTtcRows;
  Dataset d;
  ASSERT_TRUE(ParseDataFile(ttc, "run.dat", DataFileOptions(), &d).ok());
  EXPECT_EQ(d.format(), "TTC");
  ASSERT_TRUE(ParseDataFile(ttc, "<stdin>", DataFileOptions(), &d).ok());  // sniffed
  EXPECT_EQ(d.format(), "TTC");
  ASSERT_TRUE(ParseDataFile("a;b\n1;2\n", "rig.csv", DataFileOptions(), &d).ok());
  EXPECT_EQ(d.format(), "CSV");
  EXPECT_EQ(d.axes(), Axes::kIsoW);
  EXPECT_EQ(d.unit(0), "");
  DataFileOptions csv;
  csv.format = DataFormat::kCsv;
  const Status status = ParseDataFile("a,b\n1,2\n", "old.dat", csv, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.format(), "CSV");
  DataFormat format;
  EXPECT_TRUE(StringToDataFormat("ttc", &format));
  EXPECT_EQ(format, DataFormat::kTtc);
  EXPECT_FALSE(StringToDataFormat("xlsx", &format));  // "mat": tests/mat_file_test.cc
}

TEST(DataFileTest, UnitsAndAxesOptionsOverTheFiles) {
  DataFileOptions options;
  options.units = "SA:rad,FZ:kN";
  options.axes = Axes::kIsoW;
  Dataset d;
  const Status status = ParseDataFile(std::string(kTtcHeader) + kTtcRows, "run.dat", options, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.unit(d.FindColumn("SA")), "rad");
  EXPECT_EQ(d.unit_origin(d.FindColumn("SA")), "--units");
  EXPECT_EQ(d.unit(d.FindColumn("FZ")), "kN");
  EXPECT_EQ(d.unit(d.FindColumn("FY")), "N");  // the file's
  EXPECT_EQ(d.axes(), Axes::kIsoW);
}

TEST(DataFileTest, BadUnitsNameTheFlag) {
  const struct {
    const char* units;
    const char* message;
  } cases[] = {
      {"alpha", "--units: 'alpha' is not COLUMN:UNIT"},
      {"load:N", "--units: no column 'load' in rig.csv (columns: slip, fz, fy)"},
      {"slip:furlong", "--units: unknown unit 'furlong' for column 'slip'"},
  };
  for (const auto& c : cases) {
    DataFileOptions options;
    options.units = c.units;
    Dataset d;
    const Status status = ParseDataFile("slip,fz,fy\n0.1,1000,5\n", "rig.csv", options, &d);
    EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
    EXPECT_THAT(status.message(), StartsWith(c.message));
  }
}

TEST(DataFileTest, ReadsAFileAndRefusesAMissingOne) {
  const std::string path = ::testing::TempDir() + "data_file_test_run.dat";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  const std::string text = std::string(kTtcHeader) + kTtcRows;
  std::fwrite(text.data(), 1, text.size(), file);
  std::fclose(file);
  Dataset d;
  ASSERT_TRUE(ReadDataFile(path, DataFileOptions(), &d).ok());
  EXPECT_EQ(d.source(), path);
  EXPECT_EQ(d.format(), "TTC");
  std::remove(path.c_str());
  EXPECT_EQ(ReadDataFile(path, DataFileOptions(), &d).code(), StatusCode::kIoError);
}

// Writes `text` to a fresh file in the test's temporary folder.
std::string WriteTemporaryFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  EXPECT_NE(file, nullptr);
  if (file != nullptr) {
    std::fwrite(text.data(), 1, text.size(), file);
    std::fclose(file);
  }
  return path;
}

TEST(KeptColumnsTest, HoldTheSameValuesAndUnitsAsAFullRead) {
  const std::string text = std::string(kTtcHeader) + kTtcRows;
  const Dataset full = ParseTtcOk(text);
  DataFileOptions options;
  options.columns = {"FY", "SA", "alpha"};  // order is the file's; a name it lacks is no error
  Dataset d;
  const Status status = ParseDataFile(text, "run.dat", options, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(d.column_names(), (std::vector<std::string>{"SA", "FY"}));
  EXPECT_EQ(d.column(0), full.column(3));
  EXPECT_EQ(d.column(1), full.column(9));
  EXPECT_EQ(d.unit(0), "deg");
  EXPECT_EQ(d.unit_origin(0), full.unit_origin(3));
  EXPECT_EQ(d.unit_origin(1), full.unit_origin(9));
  EXPECT_EQ(d.RowLocation(1), "run.dat:5");
}

TEST(KeptColumnsTest, MessagesStillListEveryColumnOfTheFile) {
  DataFileOptions options;
  options.columns = {"SA", "FY"};
  Dataset d;
  ASSERT_TRUE(ParseDataFile("title\nSA FZ FY\ndeg N N\n1 -1000 5\n", "run.dat", options, &d).ok());
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"SA", "FY"}));
  EXPECT_EQ(d.file_column_names(), (std::vector<std::string>{"SA", "FZ", "FY"}));
  TireData data;
  const Status status = MakeTireData(d, FindModel("magic-trick")->info(), {{"x", "SR"}}, &data);
  EXPECT_THAT(status.message(), HasSubstr("no column 'SR' for variable 'x' (columns: SA, FZ, FY;"));
}

TEST(KeptColumnsTest, ColumnsNamedByUnitsAreKeptAndChecked) {
  DataFileOptions options;
  options.columns = {"slip"};
  options.units = "fy:lbf";
  Dataset d;
  Status status = ParseDataFile("slip,fz,fy\n0.1,1000,5\n", "rig.csv", options, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"slip", "fy"}));
  EXPECT_EQ(d.unit(1), "lbf");
  options.units = "fq:lbf";  // as without the selection: the file has no such column
  status = ParseDataFile("slip,fz,fy\n0.1,1000,5\n", "rig.csv", options, &d);
  EXPECT_THAT(status.message(), StartsWith("--units: no column 'fq' in rig.csv"));
}

TEST(KeptColumnsTest, CsvCellsOfColumnsNotKeptAreCheckedAsStrictly) {
  const std::vector<std::string> texts = {
      "slip,fz,fy\n0.1,1e999,5\n", "slip,fz,fy\n0.1,,5\n", "slip,fz,fy\n0.1,1 0,5\n",
      "slip,fz,fy\n0.1,\"x\",5\n", "slip,fz,fy\n0.1,0x10,5\n", "slip,fz,fy\n0.1,1000\n"};
  DataFileOptions options;
  options.columns = {"slip"};
  for (const std::string& text : texts) {
    Dataset full, kept;
    const Status expected = ParseCsv(text, "rig.csv", &full);
    const Status status = ParseDataFile(text, "rig.csv", options, &kept);
    ASSERT_FALSE(expected.ok()) << text;
    EXPECT_EQ(status.message(), expected.message()) << text;
  }
  // Every plain number form is accepted in a column not kept.
  Dataset d;
  const Status status =
      ParseDataFile("slip,fz\n0.1,+.5\n0.2,1.\n0.3,-2e-3\n0.4,  7  \n", "rig.csv", options, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.column(0), (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
}

// A file large enough to be read in parallel slices (1 MB a slice at
// least): row i holds i, i/4 and -i, so every value is known exactly.
std::string CountingCsv(int rows) {
  std::string text = "a,b,c\n";
  for (int i = 0; i < rows; ++i) {
    text += std::to_string(i) + "," + FormatShortest(i / 4.0) + "," + std::to_string(-i) + "\n";
  }
  return text;
}

TEST(KeptColumnsTest, AFileReadInSlicesKeepsEveryRowInOrder) {
  const int rows = 300000;  // about 6 MB
  const std::string path = WriteTemporaryFile("kept_columns_test.csv", CountingCsv(rows) + "\n\n");
  DataFileOptions options;
  options.columns = {"b"};
  Dataset d;
  const Status status = ReadDataFile(path, options, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(d.num_columns(), 1);
  ASSERT_EQ(d.num_rows(), rows);
  for (int i = 0; i < rows; ++i) {
    ASSERT_EQ(d.column(0)[static_cast<size_t>(i)], i / 4.0) << "row " << i;
  }
  Dataset all;
  ASSERT_TRUE(ReadDataFile(path, DataFileOptions(), &all).ok());
  EXPECT_EQ(all.column(1), d.column(0));
  EXPECT_EQ(all.column(2)[static_cast<size_t>(rows - 1)], -(rows - 1));
  std::remove(path.c_str());
}

TEST(KeptColumnsTest, AnErrorLateInAColumnNotKeptNamesItsLineAndColumn) {
  std::string text = CountingCsv(300000);
  // Row 250 000 is line 250 002; its cell of c starts after "250000,62500,".
  const std::string row = "250000,62500,-250000\n";
  const size_t at = text.find("\n" + row) + 1;
  ASSERT_NE(at, std::string::npos + 1);
  text.replace(at, row.size(), "250000,62500,-25x000\n");
  const std::string path = WriteTemporaryFile("kept_columns_error_test.csv", text);
  DataFileOptions options;
  options.columns = {"a"};
  Dataset d;
  const Status status = ReadDataFile(path, options, &d);
  EXPECT_EQ(status.message(),
            path + ":250002:14: column 'c': not a plain decimal number: '-25x000'");
  std::remove(path.c_str());
}

TEST(KeptColumnsTest, ColumnsForModelNamesTheMappedTheDefaultAndTheTtcColumns) {
  // magic-trick: x (default column slip_ratio), fz (fz; a TTC file's FZ)
  // and y (fx; no TTC channel stands for a variable named y), from
  // model_variables.cc and TtcVariableColumns (keyed by variable name).
  const ModelInfo& info = FindModel("magic-trick")->info();
  EXPECT_EQ(ColumnsForModel(info, {{"x", "SA"}}),
            (std::vector<std::string>{"SA", "fz", "FZ", "fx"}));
  EXPECT_EQ(ColumnsForModel(info, {}), (std::vector<std::string>{"slip_ratio", "fz", "FZ", "fx"}));
}

// ------------------------------------------- conversion on load (MakeTireData)

TEST(ConversionTest, EachVariableTakesItsSaeSignFromTheDerivation) {
  // One SAE row with every MF 6.1 variable at a value whose sign shows:
  // docs/data.md, "SAE to ISO-W": alpha, fz, fy, mz flip; kappa, gamma, vx,
  // p, fx do not.
  const auto mf = Mf61();
  const ModelInfo& info = mf->model->info();
  Dataset d("sae.csv");
  const std::vector<std::pair<std::string, double>> columns = {
      {"fz", -2000.0}, {"kappa", 0.05}, {"alpha", 0.1}, {"gamma", 0.02}, {"vx", 16.0},
      {"p", 2e5},      {"fx", 300.0},   {"fy", 400.0},  {"mz", 12.0}};
  for (const auto& [name, value] : columns) ASSERT_TRUE(d.AddColumn(name, {value}).ok());
  d.set_axes(Axes::kSae);
  TireData data;
  const Status status = MakeTireData(d, info, {}, &data);
  ASSERT_TRUE(status.ok()) << status.message();
  const std::map<std::string, double> iso = {{"fz", 2000.0}, {"kappa", 0.05}, {"alpha", -0.1},
                                             {"gamma", 0.02}, {"vx", 16.0},   {"p", 2e5},
                                             {"fx", 300.0},  {"fy", -400.0}, {"mz", -12.0}};
  for (int k = 0; k < info.num_inputs(); ++k) {
    EXPECT_EQ(data.inputs[static_cast<size_t>(k)][0], iso.at(info.inputs[static_cast<size_t>(k)].name))
        << info.inputs[static_cast<size_t>(k)].name;
  }
  for (int c = 0; c < info.num_channels(); ++c) {
    EXPECT_EQ(data.channels[static_cast<size_t>(c)][0],
              iso.at(info.channels[static_cast<size_t>(c)].name))
        << info.channels[static_cast<size_t>(c)].name;
  }
  // The longitudinal models' fz flips too; their slip ratio x and force y
  // (Fx) do not.
  const ModelInfo& trick = FindModel("magic-trick")->info();
  EXPECT_EQ(trick.inputs[static_cast<size_t>(trick.FindInput("fz"))].sae_sign, -1.0);
  EXPECT_EQ(trick.inputs[static_cast<size_t>(trick.FindInput("x"))].sae_sign, 1.0);
  EXPECT_EQ(trick.channels[0].sae_sign, 1.0);
}

TEST(ConversionTest, TtcUnitsAreConvertedToSiAndTheReadingIsRecorded) {
  const auto mf = Mf61();
  TireData data;
  const Status status =
      MakeTireData(ParseTtcOk(std::string(kTtcHeader) + kTtcRows), mf->model->info(), {}, &data);
  ASSERT_TRUE(status.ok()) << status.message();
  const ModelInfo& info = mf->model->info();
  auto input = [&](const char* name) { return data.inputs[static_cast<size_t>(info.FindInput(name))][0]; };
  EXPECT_DOUBLE_EQ(input("alpha"), 3.5 * M_PI / 180.0);  // SA -3.5 deg SAE
  EXPECT_DOUBLE_EQ(input("gamma"), 1.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(input("fz"), 1100.0);
  EXPECT_DOUBLE_EQ(input("vx"), 40.21 / 3.6);
  EXPECT_DOUBLE_EQ(input("p"), 83200.0);
  EXPECT_DOUBLE_EQ(input("kappa"), -0.002);
  EXPECT_EQ(data.channels[static_cast<size_t>(info.FindChannel("fy"))][0], -1500.0);
  EXPECT_EQ(data.channels[static_cast<size_t>(info.FindChannel("mz"))][0], 35.0);
  EXPECT_EQ(data.input_columns[static_cast<size_t>(info.FindInput("alpha"))], "SA");
  EXPECT_EQ(DescribeReading(data.reading),
            "TTC, SAE -> ISO-W; FZ N, SR SAE, SA deg, IA deg, V kph, P kPa, FX N, FY N, MZ N-m");
}

TEST(ConversionTest, ColumnsMapStillOverridesTheTtcDefaults) {
  // The Magic Trick as a lateral curve: y(x) from SA and FY, by hand.
  ColumnMap columns = {{"x", "SA"}, {"y", "FY"}};
  TireData data;
  const Status status = MakeTireData(ParseTtcOk(std::string(kTtcHeader) + kTtcRows),
                                     FindModel("magic-trick")->info(), columns, &data);
  ASSERT_TRUE(status.ok()) << status.message();
  // x and y keep their SAE signs (sae_sign +1: a slip ratio and Fx by
  // default); the angle is in rad.
  EXPECT_DOUBLE_EQ(data.inputs[0][0], -3.5 * M_PI / 180.0);
  EXPECT_EQ(data.inputs[1][0], 1100.0);
  EXPECT_EQ(data.channels[0][0], 1500.0);
}

TEST(ConversionTest, ValuesOutsideTheirRangeAfterConversionNameLineAndBothValues) {
  const auto mf = Mf61();
  Dataset d;
  const std::string header = "t\nSA FZ FY\ndeg N N\n";
  TireData data;
  Status status = MakeTireData(ParseTtcOk(header + "1 -1000 5\n92 -1000 5\n"), mf->model->info(), {}, &data);
  EXPECT_THAT(status.message(),
              StartsWith("run.dat:5: column 'SA': alpha = " + FormatShortest(92 * (-M_PI / 180.0)) +
                         " rad (from 92 deg in SAE axes) is outside -1.5707963267948966..1.5707963267948966 rad"));
  // A TTC load is negative (z down); a positive one is a load of the wrong sign.
  status = MakeTireData(ParseTtcOk(header + "1 -1000 5\n1 1100 5\n"), mf->model->info(), {}, &data);
  EXPECT_THAT(status.message(), StartsWith("run.dat:5: column 'FZ': fz = -1100 N (from 1100 N in "
                                           "SAE axes) is outside 0..1e+06 N"));
}

TEST(ConversionTest, UnitsOfTheWrongDimensionOrUnknownNameWhereTheUnitWasGiven) {
  const auto mf = Mf61();
  const ModelInfo& info = mf->model->info();
  TireData data;
  // The file's own unknown unit: the units line's position ("t\n" + "SA FZ\n": SA's unit at 3:1).
  Status status = MakeTireData(ParseTtcOk("t\nSA FZ\ndg N\n1 -1000\n"), info, {}, &data);
  EXPECT_THAT(status.message(), StartsWith("run.dat:3:1: column 'SA': unknown unit 'dg' for alpha "
                                           "(units of an angle: rad"));
  status = MakeTireData(ParseTtcOk("t\nSA FZ\nN N\n1 -1000\n"), info, {}, &data);
  EXPECT_EQ(status.message(),
            "run.dat:3:1: column 'SA': unit 'N' is a force, but alpha is an angle (rad)");
  // An unknown unit on a channel no model reads is no error.
  EXPECT_TRUE(MakeTireData(ParseTtcOk("t\nSA FZ RST\ndeg N degC\n1 -1000 30\n"), info, {}, &data).ok());
  // --units: the flag.
  DataFileOptions options;
  options.units = "fz:deg";
  Dataset d;
  ASSERT_TRUE(ParseDataFile("alpha,fz,fy\n0.1,1000,5\n", "rig.csv", options, &d).ok());
  status = MakeTireData(d, info, {}, &data);
  EXPECT_EQ(status.message(), "--units: column 'fz': unit 'deg' is an angle, but fz is a force (N)");
}

// The same data written as an ISO-W SI CSV and as a SAE TTC file in deg
// fit the same curve: the conversion is exact here ((-a) * (-b) == a * b),
// so the laid-out data and the fits are equal to the bit.
TEST(ConversionTest, ATtcFileFitsTheSameCurveAsTheEquivalentIsoCsv) {
  const auto mf = Mf61();
  const Model& model = *mf->model;
  const ModelInfo& info = model.info();
  // The ISO-W rows: alpha -10..10 deg at three loads; fy from the file's
  // coefficients.
  Dataset grid("grid");
  std::vector<double> alpha_deg, alpha, fz;
  for (double load : {2000.0, 4000.0, 6000.0}) {
    for (int k = -20; k <= 20; ++k) {
      alpha_deg.push_back(0.5 * k);
      alpha.push_back(0.5 * k * (M_PI / 180.0));
      fz.push_back(load);
    }
  }
  ASSERT_TRUE(grid.AddColumn("alpha", alpha).ok());
  ASSERT_TRUE(grid.AddColumn("fz", fz).ok());
  TireData inputs;
  ASSERT_TRUE(MakeTireData(grid, info, {}, &inputs).ok());
  std::vector<std::vector<double>> outputs;
  ASSERT_TRUE(model.EvaluateRows(mf->values, inputs, &outputs).ok());
  const std::vector<double>& fy = outputs[static_cast<size_t>(info.FindChannel("fy"))];
  std::string csv = "alpha,fz,fy\n";
  std::string ttc = "synthetic run\nSA\tFZ\tFY\ndeg\tN\tN\n";
  for (size_t r = 0; r < fy.size(); ++r) {
    csv += FormatShortest(alpha[r]) + "," + FormatShortest(fz[r]) + "," + FormatShortest(fy[r]) + "\n";
    ttc += FormatShortest(-alpha_deg[r]) + " " + FormatShortest(-fz[r]) + " " +
           FormatShortest(-fy[r]) + "\n";
  }
  std::vector<FitSummary> fits;
  std::vector<TireData> laid_out;
  for (const auto& [text, source] : {std::make_pair(csv, std::string("iso.csv")),
                                     std::make_pair(ttc, std::string("sae.dat"))}) {
    Dataset d;
    Status status = ParseDataFile(text, source, DataFileOptions(), &d);
    ASSERT_TRUE(status.ok()) << status.message();
    TireData data;
    status = MakeTireData(d, info, {}, &data);
    ASSERT_TRUE(status.ok()) << status.message();
    ObjectiveOptions options;
    ASSERT_TRUE(ParseParameterSelection("PDY1,PKY1", "--free", info, &options.free).ok());
    std::unique_ptr<Objective> objective;
    status = Objective::Create(model, data, options, &objective);
    ASSERT_TRUE(status.ok()) << status.message();
    std::vector<double> start = mf->values;
    start[static_cast<size_t>(info.FindParameter("PDY1"))] *= 0.9;
    start[static_cast<size_t>(info.FindParameter("PKY1"))] *= 1.1;
    FitSummary fit;
    status = Fit(*objective, start, FitOptions(), &fit);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_TRUE(fit.converged);
    fits.push_back(fit);
    laid_out.push_back(std::move(data));
  }
  EXPECT_EQ(laid_out[0].inputs, laid_out[1].inputs);
  EXPECT_EQ(laid_out[0].channels, laid_out[1].channels);
  EXPECT_EQ(fits[0].parameters, fits[1].parameters);
  // And the fit recovers the file's coefficients it started away from.
  const size_t pdy1 = static_cast<size_t>(info.FindParameter("PDY1"));
  EXPECT_NEAR(fits[1].parameters[pdy1], mf->values[pdy1], 1e-8 * std::abs(mf->values[pdy1]));
}

}  // namespace
}  // namespace tirefit
