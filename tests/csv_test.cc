// Tests of the strict CSV reader and the shortest-form writer (tirefit/io/csv.h).
//
// Expected values are hand-derived from the input texts: a line is counted
// from 1 at the top of the file (a CRLF is one line end), a column is the
// 1-based byte offset in its line, counted after a UTF-8 byte-order mark. The
// contract under test is the one in csv.h: bad input gives kInvalidInput with
// "path:line:column: what is wrong", unreadable files give kIoError.

#include "tirefit/io/csv.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <ostream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fast_float/fast_float.h>

#include "tirefit/io/dataset.h"
#include "tirefit/status.h"
#include "util/numbers.h"

namespace tirefit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

uint64_t Bits(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

Dataset ParseOk(const std::string& text) {
  Dataset dataset;
  const Status status = ParseCsv(text, "t.csv", &dataset);
  EXPECT_TRUE(status.ok()) << status.message();
  return dataset;
}

// A per-test directory under the GoogleTest temp dir.
std::string MakeTempDir() {
  std::string pattern = ::testing::TempDir() + "csv_test.XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const char* made = mkdtemp(buffer.data());
  EXPECT_NE(made, nullptr);
  return made == nullptr ? ::testing::TempDir() : std::string(made);
}

// ---------------------------------------------------------------- good input

TEST(ParseCsvTest, ReadsLfFile) {
  const Dataset d = ParseOk("slip_ratio,fz,fx\n-0.2,1,-1.5\n0.02,501,250.25\n");
  ASSERT_EQ(d.num_columns(), 3);
  ASSERT_EQ(d.num_rows(), 2);
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"slip_ratio", "fz", "fx"}));
  EXPECT_EQ(d.column(0), (std::vector<double>{-0.2, 0.02}));
  EXPECT_EQ(d.column(1), (std::vector<double>{1.0, 501.0}));
  EXPECT_EQ(d.column(2), (std::vector<double>{-1.5, 250.25}));
  EXPECT_EQ(d.FindColumn("fx"), 2);
  EXPECT_EQ(d.FindColumn("nope"), -1);
  // Row r came from line r + 2 (line 1 is the header).
  EXPECT_EQ(d.source(), "t.csv");
  EXPECT_EQ(d.RowLocation(0), "t.csv:2");
  EXPECT_EQ(d.RowLocation(1), "t.csv:3");
}

TEST(ParseCsvTest, ReadsCrlfFileLikeLf) {
  const Dataset lf = ParseOk("a,b\n1,2\n3,4\n");
  const Dataset crlf = ParseOk("a,b\r\n1,2\r\n3,4\r\n");
  EXPECT_EQ(crlf.column_names(), lf.column_names());
  EXPECT_EQ(crlf.column(0), lf.column(0));
  EXPECT_EQ(crlf.column(1), lf.column(1));
  EXPECT_EQ(crlf.num_rows(), 2);
}

TEST(ParseCsvTest, SkipsUtf8ByteOrderMark) {
  const Dataset d = ParseOk("\xEF\xBB\xBFslip_ratio,fx\n0.1,2\n");
  // The BOM must not become part of the first column's name.
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"slip_ratio", "fx"}));
  EXPECT_EQ(d.FindColumn("slip_ratio"), 0);
}

TEST(ParseCsvTest, AcceptsQuotedHeaderNamesAndCells) {
  const Dataset d = ParseOk("\"slip ratio\",\"f\"\"z\",fx\n\"0.5\",\"1e3\",-2\n");
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"slip ratio", "f\"z", "fx"}));
  EXPECT_EQ(d.column(0)[0], 0.5);
  EXPECT_EQ(d.column(1)[0], 1000.0);
  EXPECT_EQ(d.column(2)[0], -2.0);
}

TEST(ParseCsvTest, TrimsSpacesAndTabsAroundCells) {
  const Dataset d = ParseOk(" a ,\tb\t, \"c\" \n 1 ,\t2\t, \"3\" \n");
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(d.column(0)[0], 1.0);
  EXPECT_EQ(d.column(1)[0], 2.0);
  EXPECT_EQ(d.column(2)[0], 3.0);
}

TEST(ParseCsvTest, IgnoresTrailingBlankLines) {
  EXPECT_EQ(ParseOk("a\n1\n\n\n").num_rows(), 1);
  EXPECT_EQ(ParseOk("a\n1\n  \n\t\n").num_rows(), 1);
  EXPECT_EQ(ParseOk("a\r\n1\r\n\r\n\r\n").num_rows(), 1);
}

TEST(ParseCsvTest, AcceptsLastLineWithoutNewline) {
  const Dataset d = ParseOk("a,b\n1,2\n3,4");
  ASSERT_EQ(d.num_rows(), 2);
  EXPECT_EQ(d.column(1)[1], 4.0);
}

TEST(ParseCsvTest, ParsesPlainDecimalAndExponentForms) {
  // Each text is in the grammar [+-]?(digits[.digits]|.digits)([eE][+-]?digits)?
  // and its value is the nearest double to the decimal, as a C++ literal gives.
  const Dataset d =
      ParseOk("v\n1e3\n1E-3\n-2.5e+2\n.5\n+3\n+.5e1\n007\n-0\n6.02214076e23\n"
              "1.7976931348623157e308\n");
  EXPECT_EQ(d.column(0), (std::vector<double>{1e3, 1e-3, -2.5e2, 0.5, 3.0, 5.0, 7.0, -0.0,
                                              6.02214076e23, 1.7976931348623157e308}));
  EXPECT_TRUE(std::signbit(d.column(0)[7]));  // "-0" is negative zero
}

TEST(ParseCsvTest, AcceptsSubnormals) {
  // 5e-324 is the smallest subnormal double; 2.2250738585072011e-308 is just
  // below DBL_MIN. Both are representable, so must be accepted.
  const Dataset d = ParseOk("v\n5e-324\n2.2250738585072011e-308\n");
  EXPECT_EQ(d.column(0)[0], std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(d.column(0)[1], 2.2250738585072011e-308);
}

TEST(ParseCsvTest, UnderflowReadsAsSignedZero) {
  // Below the smallest subnormal (5e-324) the nearest double is zero, as
  // strtod gives; fast_float 3.9 (Debian 12) rounds it silently, fast_float
  // >= 4 reports result_out_of_range. Pinned so that neither changes it.
  const Dataset d = ParseOk("v\n1e-400\n-1e-400\n2e-324\n");
  EXPECT_EQ(d.column(0), (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_FALSE(std::signbit(d.column(0)[0]));
  EXPECT_TRUE(std::signbit(d.column(0)[1]));
}

TEST(ParseCsvTest, ColumnNamedLikeANumberIsNotARepeatedHeader) {
  // Only the whole header line is all-numeric-forbidden; a single column may
  // be called "1", and a data row starting with 1 is still data.
  const Dataset d = ParseOk("1,x\n1,5\n2,6\n");
  ASSERT_EQ(d.num_rows(), 2);
  EXPECT_EQ(d.column(0), (std::vector<double>{1.0, 2.0}));
}

TEST(ReadCsvTest, ReadsBundledBeckmanFile) {
  // datasets/beckman-ferrari-fx.csv: Beckman's Do loops over 21 slips
  // (-0.2:0.2:0.02) and 16 loads (1:8000:500) = 336 rows; its first data line
  // is "-0.2,1,-1.161670983525012".
  const std::string path = std::string(TIREFIT_DATASETS_DIR) + "/beckman-ferrari-fx.csv";
  Dataset d;
  const Status status = ReadCsv(path, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"slip_ratio", "fz", "fx"}));
  EXPECT_EQ(d.num_rows(), 336);
  EXPECT_EQ(d.column(0)[0], -0.2);
  EXPECT_EQ(d.column(1)[0], 1.0);
  EXPECT_EQ(d.column(2)[0], -1.161670983525012);
  EXPECT_EQ(d.source(), path);
  EXPECT_EQ(d.RowLocation(335), path + ":337");
}

// ----------------------------------------------------------------- round trip

TEST(FormatCsvTest, WritesShortestForms) {
  Dataset d("mem");
  ASSERT_TRUE(d.AddColumn("v", {0.1, 1e-300, -0.0, 5e-324, 1.0, 1e21}).ok());
  ASSERT_TRUE(d.AddColumn("w", {1.0 / 3.0, 2.0, 3.0, 4.0, 5.5, -7.0}).ok());
  // std::to_chars shortest round-trip forms, derived by hand: 1/3 needs all
  // 16 digits, 1e21 is written in exponent form.
  EXPECT_EQ(FormatCsv(d),
            "v,w\n"
            "0.1,0.3333333333333333\n"
            "1e-300,2\n"
            "-0,3\n"
            "5e-324,4\n"
            "1,5.5\n"
            "1e+21,-7\n");
}

TEST(FormatCsvTest, RoundTripIsBitExact) {
  const std::vector<double> special = {0.1,
                                       1e-300,
                                       -0.0,
                                       0.0,
                                       5e-324,
                                       -5e-324,
                                       std::numeric_limits<double>::max(),
                                       std::numeric_limits<double>::lowest(),
                                       std::numeric_limits<double>::min(),
                                       2.2250738585072009e-308,  // largest subnormal
                                       1.0 / 3.0,
                                       3.141592653589793,
                                       9007199254740993.0,
                                       123456789012345680.0};
  std::vector<double> values = special;
  // Plus random finite bit patterns over the whole range of exponents.
  std::mt19937_64 random(20240601);
  while (values.size() < 2000) {
    uint64_t bits = random();
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof(value));
    if (std::isfinite(value)) values.push_back(value);
  }
  Dataset original("mem");
  ASSERT_TRUE(original.AddColumn("x", values).ok());
  std::vector<double> reversed(values.rbegin(), values.rend());
  ASSERT_TRUE(original.AddColumn("y", reversed).ok());

  Dataset back;
  const Status status = ParseCsv(FormatCsv(original), "round-trip", &back);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(back.column_names(), original.column_names());
  ASSERT_EQ(back.num_rows(), original.num_rows());
  for (int j = 0; j < 2; ++j) {
    for (size_t r = 0; r < values.size(); ++r) {
      ASSERT_EQ(Bits(back.column(j)[r]), Bits(original.column(j)[r]))
          << "column " << j << " row " << r << " value " << original.column(j)[r];
    }
  }
}

// ------------------------------------------------------------------ bad input

struct BadCsv {
  const char* name;
  std::string text;
  const char* prefix;  // exact start of the message: "t.csv:line:column: "
  const char* detail;  // a fragment of the explanation
};

// Names the case in failure messages instead of dumping its bytes.
void PrintTo(const BadCsv& value, std::ostream* os) { *os << value.name; }

class BadCsvTest : public ::testing::TestWithParam<BadCsv> {};

TEST_P(BadCsvTest, IsRejectedWithLineAndColumn) {
  const BadCsv& bad = GetParam();
  Dataset dataset;
  const Status status = ParseCsv(bad.text, "t.csv", &dataset);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput) << status.message();
  EXPECT_THAT(status.message(), StartsWith(bad.prefix));
  EXPECT_THAT(status.message(), HasSubstr(bad.detail));
  // One line: the CLI prints it after "tirefit: ".
  EXPECT_EQ(status.message().find('\n'), std::string::npos) << status.message();
  EXPECT_EQ(dataset.num_columns(), 0);
}

// Every bad cell below sits in line 3, column 6 ("0.25," is 5 bytes).
BadCsv BadCell(const char* name, const std::string& cell, const char* detail) {
  return {name, "x,y\n0.5,1\n0.25," + cell + "\n", "t.csv:3:6: ", detail};
}

INSTANTIATE_TEST_SUITE_P(
    Structure, BadCsvTest,
    ::testing::Values(
        BadCsv{"EmptyFile", "", "t.csv:1:1: ", "empty"},
        BadCsv{"WhitespaceOnly", " \n\t\n\r\n", "t.csv:1:1: ", "empty"},
        BadCsv{"HeaderOnly", "slip_ratio,fz,fx\n", "t.csv:2:1: ", "no data rows"},
        BadCsv{"HeaderOnlyNoNewline", "slip_ratio,fz,fx", "t.csv:2:1: ", "no data rows"},
        BadCsv{"HeaderOnlyThenBlankLines", "a,b\n\n\n", "t.csv:2:1: ", "no data rows"},
        BadCsv{"NoHeader", "0.1,1,2\n0.2,1,3\n", "t.csv:1:1: ", "no header"},
        BadCsv{"EmptyColumnName", "a,,c\n1,2,3\n", "t.csv:1:3: ", "empty column name"},
        BadCsv{"EmptyLastColumnName", "a,b,\n1,2,3\n", "t.csv:1:5: ", "empty column name"},
        BadCsv{"DuplicatedColumn", "a,b,a\n1,2,3\n", "t.csv:1:5: ", "duplicated column name 'a'"},
        BadCsv{"DuplicatedQuotedColumn", "\"a\",\"a\"\n1,2\n", "t.csv:1:5: ", "duplicated"},
        BadCsv{"DuplicatedAfterBom", "\xEF\xBB\xBF" "ab,ab\n1,2\n", "t.csv:1:4: ", "duplicated"},
        BadCsv{"RowTooFewCells", "a,b,c\n1,2,3\n4,5\n", "t.csv:3:4: ", "expected 3 cells, found 2"},
        BadCsv{"RowOneCell", "a,b,c\n1\n", "t.csv:2:2: ", "expected 3 cells, found 1"},
        BadCsv{"RowTooManyCells", "a,b,c\n1,2,3,4\n", "t.csv:2:7: ", "found more"},
        BadCsv{"TruncatedLastRow", "a,b,c\n1,2,3\n4,5", "t.csv:3:4: ", "expected 3 cells"},
        BadCsv{"TruncatedAfterComma", "a,b,c\n1,2,3\n4,5,", "t.csv:3:5: ", "empty cell"},
        BadCsv{"HeaderRepeated", "a,b\n1,2\n3,4\na,b\n5,6\n", "t.csv:4:1: ", "header repeated"},
        BadCsv{"BlankLineBetweenRows", "a,b\n1,2\n\n3,4\n", "t.csv:3:1: ", "blank line"},
        BadCsv{"BlanksLineBetweenRows", "a,b\n1,2\n \t\n3,4\n", "t.csv:3:1: ", "blank line"},
        BadCsv{"CrlfLinesCounted", "a,b\r\n1,2\r\n3,x\r\n", "t.csv:3:3: ", "column 'b'"},
        BadCsv{"EmptyCell", "a,b\n1,\n", "t.csv:2:3: ", "column 'b': empty cell"},
        BadCsv{"EmptyFirstCell", "a,b\n,1\n", "t.csv:2:1: ", "column 'a': empty cell"},
        BadCsv{"EmptyQuotedCell", "a,b\n1,\"\"\n", "t.csv:2:3: ", "empty cell"},
        BadCsv{"UnterminatedQuote", "a,b\n1,\"2", "t.csv:2:3: ", "unterminated"},
        BadCsv{"UnterminatedQuoteInHeader", "a,\"b\n", "t.csv:1:3: ", "line break inside"},
        BadCsv{"TextAfterClosingQuote", "a,b\n1,\"2\"x\n", "t.csv:2:6: ", "after a closing quote"},
        BadCsv{"StrayQuoteInUnquotedCell", "a,b\n1,2\"3\n", "t.csv:2:4: ", "stray quote"},
        BadCsv{"LineBreakInsideQuotes", "a,b\n1,\"2\n3\"\n", "t.csv:2:3: ", "line break inside"},
        BadCsv{"NulByteInCell", std::string("a,b\n1,2\0" "5\n", 10), "t.csv:2:4: ", "0x00"},
        BadCsv{"NulByteInHeader", std::string("a\0,b\n1,2\n", 9), "t.csv:1:2: ", "0x00"},
        BadCsv{"ControlByteInCell", "a,b\n1,\x01\x02\n", "t.csv:2:3: ", "binary data"},
        BadCsv{"ControlByteInQuotedCell", "a,b\n1,\"2\x1b\"\n", "t.csv:2:5: ", "0x1b"},
        BadCsv{"DelByte", "a,b\n1,2\x7f\n", "t.csv:2:4: ", "0x7f"},
        BadCsv{"BinaryFile", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10), "t.csv:1:1: ",
               "binary data"}),
    [](const ::testing::TestParamInfo<BadCsv>& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Numbers, BadCsvTest,
    ::testing::Values(BadCell("NonNumeric", "abc", "column 'y': not a plain decimal number"),
                      BadCell("NaN", "NaN", "not a plain decimal number"),
                      BadCell("LowerNan", "nan", "not a plain decimal number"),
                      BadCell("Inf", "Inf", "not a plain decimal number"),
                      BadCell("LowerInf", "inf", "not a plain decimal number"),
                      BadCell("MinusInfinity", "-infinity", "not a plain decimal number"),
                      BadCell("Overflow", "1e999", "out of the range of a double"),
                      BadCell("NegativeOverflow", "-1e999", "out of the range of a double"),
                      BadCell("Hex", "0x10", "not a plain decimal number"),
                      BadCell("InnerSpace", "1 2", "not a plain decimal number"),
                      BadCell("TwoDots", "1.2.3", "not a plain decimal number"),
                      BadCell("ExponentWithoutDigits", "1e", "not a plain decimal number"),
                      BadCell("ExponentSignOnly", "1e+", "not a plain decimal number"),
                      BadCell("DotOnly", ".", "not a plain decimal number"),
                      BadCell("MinusOnly", "-", "not a plain decimal number"),
                      BadCell("TwoSigns", "+-1", "not a plain decimal number"),
                      BadCell("Comma decimal", "\"1,5\"", "not a plain decimal number"),
                      BadCell("QuotedWord", "\"abc\"", "not a plain decimal number"),
                      BadCell("Unit", "3N", "not a plain decimal number")),
    [](const ::testing::TestParamInfo<BadCsv>& info) {
      std::string name = info.param.name;
      for (char& c : name) {
        if (c == ' ') c = '_';
      }
      return name;
    });

TEST(ParseCsvTest, ShowsTheOffendingCellInTheMessage) {
  Dataset d;
  const Status status = ParseCsv("x,y\n1,0x1F\n", "t.csv", &d);
  EXPECT_EQ(status.message(), "t.csv:2:3: column 'y': not a plain decimal number: '0x1F'");
}

TEST(ParseCsvTest, ShowsControlBytesEscaped) {
  Dataset d;
  const Status status = ParseCsv(std::string("x,y\n1,2\0\n", 9), "t.csv", &d);
  EXPECT_EQ(status.message(), "t.csv:2:4: binary data: byte 0x00 is not text");
}

TEST(ParseCsvTest, UsesSourceNameInMessages) {
  Dataset d;
  const Status status = ParseCsv("a\nq\n", "/data/rig 7.csv", &d);
  EXPECT_THAT(status.message(), StartsWith("/data/rig 7.csv:2:1: "));
}

// ------------------------------------------------- rejected parse keeps output

TEST(ParseCsvTest, RejectedParseLeavesDatasetUnchanged) {
  // csv.cc builds the columns locally and assigns *dataset only after the
  // last row was read, so a failure anywhere must leave the old contents.
  Dataset d = ParseOk("old,cols\n1,2\n3,4\n");
  const std::vector<std::string> bad = {
      "",                          // empty
      "a,b\n",                     // header only
      "a,b\n1,2\n3,4\n5,x\n",      // error on the last row, after rows were read
      "a,b\n1,2\n3\n",             // ragged
      "c,d\n1,2\n\n3,4\n",         // blank line between rows
  };
  for (const std::string& text : bad) {
    SCOPED_TRACE(text);
    ASSERT_FALSE(ParseCsv(text, "bad.csv", &d).ok());
    EXPECT_EQ(d.source(), "t.csv");
    EXPECT_EQ(d.column_names(), (std::vector<std::string>{"old", "cols"}));
    ASSERT_EQ(d.num_rows(), 2);
    EXPECT_EQ(d.column(0), (std::vector<double>{1.0, 3.0}));
    EXPECT_EQ(d.column(1), (std::vector<double>{2.0, 4.0}));
  }
}

// --------------------------------------------------------------------- files

TEST(ReadCsvTest, MissingFileIsIoError) {
  const std::string path = MakeTempDir() + "/missing.csv";
  Dataset d = ParseOk("keep\n1\n");
  const Status status = ReadCsv(path, &d);
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_THAT(status.message(), StartsWith(path + ": "));
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"keep"}));
}

TEST(ReadCsvTest, DirectoryIsIoError) {
  const std::string dir = MakeTempDir();
  Dataset d;
  const Status status = ReadCsv(dir, &d);
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_THAT(status.message(), StartsWith(dir + ": "));
  EXPECT_THAT(status.message(), HasSubstr("directory"));
}

TEST(ReadCsvTest, BadFileNamesPathLineAndColumn) {
  const std::string path = MakeTempDir() + "/rig.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "slip_ratio,fz,fx\r\n0.1,1000,500\r\n0.2,1000,NaN\r\n";
  }
  Dataset d;
  const Status status = ReadCsv(path, &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  // Line 3, column 10: "0.2,1000," is 9 bytes.
  EXPECT_THAT(status.message(), StartsWith(path + ":3:10: "));
}

TEST(ReadCsvTest, EmptyFileIsInvalidInput) {
  const std::string path = MakeTempDir() + "/empty.csv";
  { std::ofstream out(path); }
  Dataset d;
  const Status status = ReadCsv(path, &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), StartsWith(path + ":1:1: "));
}

// Dataset::AddColumn refuses, with a Status, what it used to CHECK-fail on
// (dataset.h): a name already taken, a length that differs from the columns
// already present. Nothing is added then.
TEST(DatasetTest, AddColumnRefusesATakenNameAndAWrongLength) {
  Dataset dataset("mem.csv");
  ASSERT_TRUE(dataset.AddColumn("x", {1.0, 2.0}).ok());
  const Status taken = dataset.AddColumn("x", {3.0, 4.0});
  EXPECT_EQ(taken.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(taken.message(), "mem.csv: column 'x' given twice");
  const Status longer = dataset.AddColumn("y", {1.0, 2.0, 3.0});
  EXPECT_EQ(longer.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(longer.message(), "mem.csv: column 'y' has 3 rows, the others 2");
  EXPECT_EQ(dataset.num_columns(), 1);
  EXPECT_EQ(dataset.column(0), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(dataset.FindColumn("y"), -1);
  // The first column sets the length; an empty one is a column too.
  Dataset empty("empty");
  ASSERT_TRUE(empty.AddColumn("a", {}).ok());
  EXPECT_EQ(empty.AddColumn("b", {1.0}).code(), StatusCode::kInvalidInput);
  EXPECT_EQ(empty.num_rows(), 0);
}

}  // namespace
}  // namespace tirefit

namespace tirefit {
namespace {

// Found by tests/fuzz/csv_fuzzer.cc: a header name that began with a
// byte-order mark (after blanks the reader trims) was written unquoted and
// read back as a BOM, losing the name. FormatCsv quotes every name that
// would not read back as itself.
TEST(FormatCsvNames, OddNamesReadBackAsThemselves) {
  for (const std::string& name : {std::string("\xEF\xBB\xBFz"), std::string("a,b"),
                                 std::string("say \"hi\""), std::string(" lead"),
                                 std::string("trail\t"), std::string("Fz [N]")}) {
    Dataset dataset("names.csv");
    ASSERT_TRUE(dataset.AddColumn(name, {1.5, -2.0}).ok());
    ASSERT_TRUE(dataset.AddColumn("y", {0.0, 3.0}).ok());
    Dataset again;
    const Status status = ParseCsv(FormatCsv(dataset), "again.csv", &again);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(again.column_names(), dataset.column_names());
    EXPECT_EQ(again.column(0), dataset.column(0));
  }
}

}  // namespace
}  // namespace tirefit

namespace tirefit {
namespace {

// Delimiters and comments (CsvOptions): the expected columns are read off
// the texts by hand.
TEST(CsvDelimiterTest, DetectsCommaSemicolonAndTabFromTheHeader) {
  for (const std::string& text : {std::string("a,b\n1,2.5\n"), std::string("a;b\n1;2.5\n"),
                                  std::string("a\tb\n1\t2.5\n"), std::string("a ; b\n 1 ; 2.5 \n")}) {
    const Dataset d = ParseOk(text);
    ASSERT_EQ(d.column_names(), (std::vector<std::string>{"a", "b"})) << text;
    EXPECT_EQ(d.column(1), (std::vector<double>{2.5})) << text;
  }
}

TEST(CsvDelimiterTest, MostFrequentOutsideQuotesWins) {
  // Two semicolons against one comma inside quotes: ';'.
  const Dataset d = ParseOk("\"x,1\";y;z\n1;2;3\n");
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"x,1", "y", "z"}));
}

TEST(CsvDelimiterTest, GivenDelimiterOverridesDetection) {
  // Detected, "a,b;c" is two columns split at ','; told ';', it is the
  // columns "a,b" and "c", and the row "1,5;2" has the non-number "1,5".
  Dataset d;
  CsvOptions options;
  options.delimiter = ';';
  const Status status = ParseCsv("a,b;c\n1.5;2\n", "t.csv", &d, options);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"a,b", "c"}));
  EXPECT_EQ(d.column(0), (std::vector<double>{1.5}));
  const Status refused = ParseCsv("a,b;c\n1,5;2\n", "t.csv", &d, options);
  EXPECT_THAT(refused.message(), StartsWith("t.csv:2:1: column 'a,b': not a plain decimal number"));
  options.delimiter = ',';
  const Status wrong = ParseCsv("a;b\n1;2\n", "t.csv", &d, options);
  EXPECT_THAT(wrong.message(), StartsWith("t.csv:2:1: column 'a;b': not a plain decimal number"));
}

TEST(CsvDelimiterTest, TabDelimitedKeepsSpacesAsPadding) {
  const Dataset d = ParseOk("a\tb\n 1 \t 2 \n");
  EXPECT_EQ(d.column(0), (std::vector<double>{1.0}));
  Dataset bad;
  const Status status = ParseCsv("a\tb\n1 2\t3\n", "t.csv", &bad);
  EXPECT_THAT(status.message(), StartsWith("t.csv:2:1: column 'a': not a plain decimal number"));
}

TEST(CsvDelimiterTest, OptionsAndFlagSpellings) {
  char delimiter = 'x';
  EXPECT_TRUE(ParseCsvDelimiter("tab", &delimiter));
  EXPECT_EQ(delimiter, '\t');
  EXPECT_TRUE(ParseCsvDelimiter(";", &delimiter));
  EXPECT_EQ(delimiter, ';');
  EXPECT_TRUE(ParseCsvDelimiter("", &delimiter));
  EXPECT_EQ(delimiter, 0);
  EXPECT_FALSE(ParseCsvDelimiter("|", &delimiter));
  CsvOptions options;
  options.delimiter = '|';
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  Dataset d;
  EXPECT_EQ(ParseCsv("a|b\n1|2\n", "t.csv", &d, options).code(), StatusCode::kInvalidInput);
}

TEST(CsvCommentTest, CommentsBeforeTheHeaderAndBeforeTheFirstRow) {
  // Lines 1-2 comments, 3 the header, 4-5 comments, 6 the first row.
  const Dataset d = ParseOk("# rig 4, run 12\n  # loads in N\nx,fz\n# units: -, N\n#\n0.1,1000\n0.2,2000\n");
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"x", "fz"}));
  EXPECT_EQ(d.column(1), (std::vector<double>{1000.0, 2000.0}));
  EXPECT_EQ(d.first_line(), 6);
  EXPECT_EQ(d.RowLocation(1), "t.csv:7");
}

TEST(CsvCommentTest, CommentAfterTheFirstRowIsRefused) {
  Dataset d;
  const Status status = ParseCsv("x,y\n1,2\n# late\n3,4\n", "t.csv", &d);
  EXPECT_THAT(status.message(), StartsWith("t.csv:3:1: comment line after the first data row"));
}

TEST(CsvCommentTest, OnlyCommentsIsEmptyAndCommentsThenNoRows) {
  Dataset d;
  EXPECT_THAT(ParseCsv("# nothing\n", "t.csv", &d).message(), StartsWith("t.csv:1:1: file is empty"));
  EXPECT_THAT(ParseCsv("x\n# none\n", "t.csv", &d).message(),
              StartsWith("t.csv:3:1: no data rows after the header"));
}

TEST(CsvCommentTest, NamesThatLookLikeCommentsOrDelimitersReadBack) {
  // FormatCsv quotes a name that starts with '#' or holds ';' or a tab, so
  // that detection and comments do not misread it.
  for (const std::string& name : {std::string("#n"), std::string("a;b"), std::string("a\tb")}) {
    Dataset dataset("names.csv");
    ASSERT_TRUE(dataset.AddColumn(name, {1.5}).ok());
    Dataset again;
    const Status status = ParseCsv(FormatCsv(dataset), "again.csv", &again);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(again.column_names(), dataset.column_names());
  }
}

}  // namespace
}  // namespace tirefit

// ------------------------------------- the one-pass row reader and the file
//
// A row of plain numbers with nothing around them is read in one pass
// (CsvScanner::TryPlainRow); anything else in a row sends that row to the
// cell by cell reading, which must give the values and messages it always
// gave. A file of 1 MiB or more is read in parallel slices, each from the
// file 256 kB of whole lines at a time (FileText::Copy), not from the text
// in memory: the same rows and the same messages as ParseCsv on its text.

namespace tirefit {
namespace {

// ReadCsv of `text` written to a file, which must give what ParseCsv of the
// same text gives (status and values); the file's status is returned.
Status ReadAsFileAndText(const std::string& text, Dataset* dataset) {
  const std::string path = MakeTempDir() + "/t.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  const Status status = ReadCsv(path, dataset);
  Dataset from_text;
  const Status text_status = ParseCsv(text, path, &from_text);
  EXPECT_EQ(status.message(), text_status.message());
  if (status.ok() && text_status.ok()) {
    EXPECT_EQ(dataset->column_names(), from_text.column_names());
    for (int j = 0; j < dataset->num_columns() && j < from_text.num_columns(); ++j) {
      EXPECT_TRUE(dataset->column(j) == from_text.column(j)) << "column " << j;
    }
  }
  std::remove(path.c_str());
  return status;
}

TEST(CsvRowReaderTest, RowsThatLeaveTheOnePassReaderReadAsBefore) {
  // Each row after the first has one thing the one-pass reader refuses
  // (padding, quotes, '+' signs, an exponent, a CRLF, an underflow, a
  // 300-digit number), some after cells it already read; the last line has
  // no line end. Values by hand (1e-400 underflows to 0; "1" and 299 zeros
  // is 10^299, the double nearest it is the literal 1e299's).
  const std::string text = "x,y,z\n1,2,3\n 4,5,6\n7, 8 ,9\n\"10\",11,12\n+13,+.5,14e1\n"
                           "15,16,17\r\n18,19,1e-400\n20,21,1" + std::string(299, '0') +
                           "\n-22,-.25,23.";
  const Dataset d = ParseOk(text);
  ASSERT_EQ(d.num_rows(), 9);
  EXPECT_EQ(d.column(0), (std::vector<double>{1, 4, 7, 10, 13, 15, 18, 20, -22}));
  EXPECT_EQ(d.column(1), (std::vector<double>{2, 5, 8, 11, 0.5, 16, 19, 21, -0.25}));
  EXPECT_EQ(d.column(2), (std::vector<double>{3, 6, 9, 12, 140, 17, 0, 1e299, 23}));
}

TEST(CsvRowReaderTest, ARowRefusedAfterItsFirstCellsNamesTheCellAsBefore) {
  // Columns by hand: "4,5," is 4 bytes; "4,5" ends at column 4; the cell
  // too many starts after "1,2,3,", at column 7.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"4,5,1e400\n", "t.csv:3:5: column 'z': number out of the range of a double: '1e400'"},
      {"4,5,6x\n", "t.csv:3:5: column 'z': not a plain decimal number: '6x'"},
      {"4,5\n", "t.csv:3:4: expected 3 cells, found 2 (ragged or truncated row)"},
      {"1,2,3,4\n", "t.csv:3:7: expected 3 cells, found more (ragged row)"},
      {"4,inf,6\n", "t.csv:3:3: column 'y': not a plain decimal number: 'inf'"},
      {"4,5,\"6\"x\n", "t.csv:3:8: text after a closing quote"},
  };
  for (const auto& [row, message] : cases) {
    Dataset d;
    const Status status = ParseCsv("x,y,z\n1,2,3\n" + row, "t.csv", &d);
    EXPECT_EQ(status.message(), message) << row;
  }
}

TEST(CsvRowReaderTest, NumbersAroundTheShortDecimalLimitsReadAsTheirLiterals) {
  // A decimal of at most 19 digits that is at most 2^53 as an integer is
  // read as m / 10^k, anything else by fast_float: each value must be the
  // double the compiler makes of the same literal (bit for bit), on both
  // sides of each limit: 2^53 and 2^53 + 1 (a tie, to even: 2^53), 19 and 20
  // digits, 16 and 17 significant digits, a fraction of 19 digits, -0.
  const std::string cells[] = {"9007199254740992", "9007199254740993", "1234567890123456789",
                               "12345678901234567890", "-0.1452088729406265",
                               "-0.43562661882187953", ".0000000000000000001", "0.1", "-0",
                               "5.", "-.25", "+0.3"};
  const double values[] = {9007199254740992.0, 9007199254740993.0, 1234567890123456789.0,
                           12345678901234567890.0, -0.1452088729406265, -0.43562661882187953,
                           .0000000000000000001, 0.1, -0.0, 5., -.25, +0.3};
  std::string text = "v\n";
  for (const std::string& cell : cells) text += cell + "\n";
  const Dataset d = ParseOk(text);
  ASSERT_EQ(d.num_rows(), 12);
  for (size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(Bits(d.column(0)[i]), Bits(values[i])) << cells[i];
  }
}

TEST(NumberReaderTest, EveryDecimalReadsAsFastFloatsFromChars) {
  // The one-pass reader (Clinger's division, Eisel-Lemire on the digits it
  // gathered, else fast_float's from_chars) must give from_chars' double
  // bit for bit, and stop where from_chars stops: on seeded random doubles
  // of every magnitude written as %.17g (17 significant digits, most above
  // 2^53 as an integer), in the shortest form, with 1 to 21 digits, in
  // fixed notation with leading zeros, and on random digit strings of up
  // to 25 digits with the point anywhere.
  std::mt19937_64 random(20261225);
  std::vector<std::string> numbers;
  char text[512];
  for (int i = 0; i < 40000; ++i) {
    double value = 0.0;
    const uint64_t bits = random();
    std::memcpy(&value, &bits, sizeof value);
    if (!std::isfinite(value)) continue;
    int exponent = 0;
    const double fraction = std::frexp(value, &exponent);
    const double scaled = std::ldexp(fraction, static_cast<int>(random() % 140) - 70);
    for (const double v : {value, scaled}) {
      std::snprintf(text, sizeof text, "%.17g", v);
      numbers.push_back(text);
      numbers.push_back(FormatShortest(v));
      std::snprintf(text, sizeof text, "%.*g", static_cast<int>(1 + random() % 21), v);
      numbers.push_back(text);
      std::snprintf(text, sizeof text, "%.*f", static_cast<int>(random() % 30), scaled);
      numbers.push_back(text);
    }
    std::string digits;
    const int length = 1 + static_cast<int>(random() % 25);
    for (int d = 0; d < length; ++d) digits += static_cast<char>('0' + random() % 10);
    digits.insert(random() % (digits.size() + 1), ".");
    numbers.push_back((random() % 2 ? "-" : "") + digits);
  }
  for (const std::string& number : numbers) {
    const char* end = number.data() + number.size();
    double expected = 0.0;
    const char* from = number[0] == '+' ? number.data() + 1 : number.data();
    const auto parsed = fast_float::from_chars(from, end, expected);
    double value = 0.0;
    const char* stop = ReadPlainNumberPrefix(number.data(), end, &value);
    if (parsed.ec != std::errc() || !std::isfinite(expected)) {
      EXPECT_EQ(stop, nullptr) << number;
      continue;
    }
    ASSERT_EQ(stop, parsed.ptr) << number;
    ASSERT_EQ(Bits(value), Bits(expected)) << number;
  }
}

// Rows "i,i/4,-i" from 0 to rows - 1, at least 1 MiB for 60 000 rows.
std::string CountingRows(int rows, const char* line_end = "\n") {
  std::string text = "a,b,c" + std::string(line_end);
  for (int i = 0; i < rows; ++i) {
    text += std::to_string(i) + "," + FormatShortest(i / 4.0) + "," + std::to_string(-i) + line_end;
  }
  return text;
}

TEST(CsvFileReaderTest, AFileReadInChunksKeepsEveryRow) {
  // CRLF line ends, and one line of 300 001 bytes (longer than a chunk):
  // its cell b is 0.000...1 with 300 000 zeros, which underflows to 0.
  const int rows = 120000;
  std::string text = CountingRows(rows, "\r\n");
  const std::string row = "\r\n70000,17500,-70000\r\n";
  const size_t at = text.find(row);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, row.size(), "\r\n70000,0." + std::string(299999, '0') + "1,-70000\r\n");
  Dataset d;
  const Status status = ReadAsFileAndText(text, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(d.num_rows(), rows);
  for (int i = 0; i < rows; ++i) {
    const size_t r = static_cast<size_t>(i);
    ASSERT_EQ(d.column(0)[r], i);
    ASSERT_EQ(d.column(1)[r], i == 70000 ? 0.0 : i / 4.0) << "row " << i;
    ASSERT_EQ(d.column(2)[r], -i);
  }
}

TEST(CsvFileReaderTest, ErrorsLateInAFileNameTheirLineAsInTheText) {
  // Row i is line i + 2. Messages by hand: row 100 000's cell b starts
  // after "100000," (column 8); a blank line 100 002 (before row 100 000)
  // is refused where it is.
  const std::string text = CountingRows(120000);
  const std::string row = "\n100000,25000,-100000\n";
  const size_t at = text.find(row);
  ASSERT_NE(at, std::string::npos);
  std::string bad_cell = text;
  bad_cell.replace(at, row.size(), "\n100000,25 000,-100000\n");
  std::string blank_line = text;
  blank_line.insert(at + 1, "\n");
  Dataset d;
  Status status = ReadAsFileAndText(bad_cell, &d);
  EXPECT_THAT(status.message(),
              HasSubstr(":100002:8: column 'b': not a plain decimal number: '25 000'"));
  status = ReadAsFileAndText(blank_line, &d);
  EXPECT_THAT(status.message(), HasSubstr(":100002:1: blank line between data rows"));
  // Blank lines at the end are no error, in a file as in text.
  status = ReadAsFileAndText(text + "\n \n\n", &d);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.num_rows(), 120000);
}

}  // namespace
}  // namespace tirefit
