// Tests of the MATLAB .mat reader (tirefit/io/mat_file.h) and of
// ReadDataFile's --data-format=mat and detection of .mat files.
//
// Where the expected values come from:
//  - The fixtures are written here with matio itself (the library the
//    reader uses; MAT 5, 7 compressed and 7.3), laid out as the TTC
//    distributes its runs (docs/data.md, "MATLAB .mat run files"): one
//    vector per channel, a struct `channel` with cell arrays `name` and
//    `units`, strings beside. The values are those of the bundled TTC run
//    (datasets/mf61-rig-run.dat) or small ones chosen by hand; a round trip
//    must give them back to the bit.
//  - The units of a file without `channel.units`: the Calspan ASCII_SI
//    units line (the kTtcHeader of tests/data_file_test.cc).
//  - Truncation: every prefix of a file loses data, so each must be refused.

#include "tirefit/io/mat_file.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tirefit/data/tire_data.h"
#include "tirefit/io/data_file.h"
#include "tirefit/io/ttc_file.h"
#include "tirefit/models/magic_formula_file.h"
#include "tirefit/models/model.h"
#include "mat_writer.h"

namespace tirefit {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::Form;
using testing::kForms;
using testing::MatWriter;
using testing::WriteRigRunAsMat;

const std::string kRigRun = std::string(TIREFIT_DATASETS_DIR) + "/mf61-rig-run.dat";
const std::string kMf61 = std::string(TIREFIT_TEST_DATA_DIR) + "/tir/MagicFormula61_Paramerters.tir";

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "mat_file_test_" + name; }

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

Dataset ReadOk(const std::string& path, const DataFileOptions& options = DataFileOptions()) {
  Dataset dataset;
  const Status status = ReadDataFile(path, options, &dataset);
  EXPECT_TRUE(status.ok()) << status.message();
  return dataset;
}

// ------------------------------------------------------- the same channels

TEST(MatFileTest, TheTtcRunAsAMatReadsToTheSameBitsAsTheDat) {
  const Dataset dat = ReadOk(kRigRun);
  auto mf = std::make_unique<MagicFormulaFile>();
  ASSERT_TRUE(ReadMagicFormulaFile(kMf61, mf.get()).ok());
  const ModelInfo& info = mf->model->info();
  TireData from_dat;
  ASSERT_TRUE(MakeTireData(dat, info, {}, &from_dat).ok());
  for (const Form& form : kForms) {
    SCOPED_TRACE(form.name);
    const std::string path = TempPath(std::string(form.name) + ".mat");
    WriteRigRunAsMat(dat, path, form);
    const Dataset mat = ReadOk(path);
    EXPECT_EQ(mat.format(), "MAT");
    EXPECT_EQ(mat.axes(), Axes::kSae);
    ASSERT_EQ(mat.column_names(), dat.column_names());
    EXPECT_EQ(mat.num_rows(), 6750);
    for (int j = 0; j < dat.num_columns(); ++j) {
      EXPECT_EQ(mat.column(j), dat.column(j)) << dat.column_names()[static_cast<size_t>(j)];
      EXPECT_EQ(mat.unit(j), dat.unit(j));
      EXPECT_EQ(mat.unit_origin(j), path + ": channel.units{" + std::to_string(j + 1) + "}");
    }
    EXPECT_EQ(mat.variable_columns(), TtcVariableColumns());
    EXPECT_EQ(mat.RowLocation(0), path + ":1");  // row 1 of the vectors
    // And the model sees the same SI, ISO-W data.
    TireData from_mat;
    ASSERT_TRUE(MakeTireData(mat, info, {}, &from_mat).ok());
    EXPECT_EQ(from_mat.inputs, from_dat.inputs);
    EXPECT_EQ(from_mat.channels, from_dat.channels);
    std::remove(path.c_str());
  }
}

TEST(MatFileTest, ChannelListInMatlabsUtf16IsReadAlike) {
  const std::string path = TempPath("utf16.mat");
  {
    MatWriter writer(path, MAT_FT_MAT5);
    writer.AddDoubles("SA", {-1.0, 1.0});
    writer.AddDoubles("FZ", {-300.0, -300.0});
    writer.AddChannelList({"SA", "FZ"}, {"deg", "lb"}, /*utf16=*/true);
  }
  const Dataset d = ReadOk(path);
  ASSERT_EQ(d.column_names(), (std::vector<std::string>{"SA", "FZ"}));
  EXPECT_EQ(d.unit(1), "lb");  // a USCS file's unit, from the file
}

TEST(MatFileTest, WithoutAChannelListEveryNumericVectorInFileOrderInTtcSiUnits) {
  const std::string path = TempPath("plain.mat");
  {
    MatWriter writer(path, MAT_FT_MAT5, /*compressed=*/true);
    writer.AddText("tireid", "Hoosier 43075 16x7.5-10 R25B");
    writer.AddDoubles("SA", {-4.0, 0.5, 4.0}, /*row=*/true);  // 1xN is a vector too
    writer.AddVector<float>("FZ", {-1500.5f, -1500.25f, -1499.75f}, MAT_C_SINGLE, MAT_T_SINGLE);
    writer.AddVector<int16_t>("ET", {0, 1, 2}, MAT_C_INT16, MAT_T_INT16);
    writer.AddVector<uint8_t>("Q", {7, 8, 9}, MAT_C_UINT8, MAT_T_UINT8);
    writer.AddText("testid", "Cornering");
  }
  const Dataset d = ReadOk(path);
  ASSERT_EQ(d.column_names(), (std::vector<std::string>{"SA", "FZ", "ET", "Q"}));
  EXPECT_EQ(d.column(1), (std::vector<double>{-1500.5, -1500.25, -1499.75}));  // exact in float
  EXPECT_EQ(d.column(2), (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(d.unit(0), "deg");
  EXPECT_EQ(d.unit(1), "N");
  EXPECT_EQ(d.unit(2), "s");
  EXPECT_EQ(d.unit(3), "");  // no TTC channel: SI unless --units says
  EXPECT_EQ(d.unit_origin(0), path + ": TTC SI unit (the file has no channel.units)");
  for (const auto& [channel, unit] : MatDefaultUnits()) {
    EXPECT_FALSE(unit.empty()) << channel;
  }
}

TEST(MatFileTest, UnitsAxesAndKeptColumnsOptionsApply) {
  const std::string path = TempPath("options.mat");
  {
    MatWriter writer(path, MAT_FT_MAT5);
    writer.AddDoubles("SA", {-1.0, 1.0});
    writer.AddDoubles("FZ", {-3.0, -3.0});
    writer.AddDoubles("FY", {100.0, -100.0});
    writer.AddChannelList({"SA", "FZ", "FY"}, {"deg", "N", "N"});
  }
  DataFileOptions options;
  options.units = "FZ:kN";
  options.axes = Axes::kIsoW;
  options.columns = {"SA"};
  const Dataset d = ReadOk(path, options);
  EXPECT_EQ(d.column_names(), (std::vector<std::string>{"SA", "FZ"}));  // --units keeps FZ
  EXPECT_EQ(d.file_column_names(), (std::vector<std::string>{"SA", "FZ", "FY"}));
  EXPECT_EQ(d.unit(1), "kN");
  EXPECT_EQ(d.unit_origin(1), "--units");
  EXPECT_EQ(d.axes(), Axes::kIsoW);
  options.units = "Q:N";
  Dataset ignored;
  const Status status = ReadDataFile(path, options, &ignored);
  EXPECT_THAT(status.message(), StartsWith("--units: no column 'Q' in " + path));
}

TEST(MatFileTest, FormatFromTheExtensionTheHeaderOrTheOption) {
  const std::string named = TempPath("run.mat");
  const std::string unnamed = TempPath("run.bin");
  for (const std::string& path : {named, unnamed}) {
    MatWriter writer(path, MAT_FT_MAT5);
    writer.AddDoubles("SA", {1.0});
  }
  EXPECT_EQ(ReadOk(named).format(), "MAT");
  EXPECT_EQ(ReadOk(unnamed).format(), "MAT");  // "MATLAB 5.0 MAT-file" at the start
  EXPECT_TRUE(LooksLikeMat(ReadBytes(unnamed)));
  EXPECT_TRUE(LooksLikeMat("MATLAB 7.3 MAT-file, Platform: GLNXA64"));
  EXPECT_FALSE(LooksLikeMat("MATLAB 5.0"));
  EXPECT_FALSE(LooksLikeMat("ET,FZ\n1,2\n"));
  DataFormat format;
  ASSERT_TRUE(StringToDataFormat("mat", &format));
  EXPECT_EQ(format, DataFormat::kMat);
  EXPECT_STREQ(DataFormatToString(DataFormat::kMat), "mat");
  // A CSV named .mat, or read as mat: matio cannot read it.
  const std::string csv = TempPath("csv.mat");
  WriteBytes(csv, "SA,FZ\n1,2\n");
  Dataset d;
  Status status = ReadDataFile(csv, DataFileOptions(), &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), csv + ": not a MATLAB .mat file that can be read (no MAT 5, 7 or 7.3 "
                                    "header, or a damaged one)");
  DataFileOptions as_csv;
  as_csv.format = DataFormat::kCsv;
  EXPECT_EQ(ReadOk(csv, as_csv).format(), "CSV");
  // Text in memory (standard input) cannot be a .mat: matio reads files.
  status = ParseDataFile(ReadBytes(named), "<stdin>", DataFileOptions(), &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), StartsWith("<stdin>: a MATLAB .mat file is read from its path"));
  // Nor can a pipe: its bytes are gone once read, so they are not handed
  // to matio by the pipe's path.
  const std::string fifo = TempPath("run.fifo");
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { WriteBytes(fifo, ReadBytes(named)); });
  status = ReadDataFile(fifo, DataFileOptions(), &d);
  writer.join();
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), StartsWith(fifo + ": a MATLAB .mat file is read from its path"));
  std::remove(fifo.c_str());
  std::remove(named.c_str());
  std::remove(unnamed.c_str());
  std::remove(csv.c_str());
}

TEST(MatFileTest, ThreadsReadingAtOnceGetTheSameData) {
  const std::string path = TempPath("threads.mat");
  WriteRigRunAsMat(ReadOk(kRigRun), path, kForms[2]);  // HDF5: not thread-safe itself
  const Dataset expected = ReadOk(path);
  std::vector<Dataset> read(4);
  std::vector<Status> statuses(4);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < read.size(); ++i) {
    threads.emplace_back([&, i] { statuses[i] = ReadMat(path, {}, &read[i]); });
  }
  for (std::thread& thread : threads) thread.join();
  for (size_t i = 0; i < read.size(); ++i) {
    ASSERT_TRUE(statuses[i].ok()) << statuses[i].message();
    EXPECT_EQ(read[i].column(3), expected.column(3));
  }
  std::remove(path.c_str());
}

// ------------------------------------------------------------ bad files

struct BadMat {
  const char* name;
  void (*write)(MatWriter*);
  const char* message;  // after "PATH: "
};

class BadMatTest : public ::testing::TestWithParam<BadMat> {};

TEST_P(BadMatTest, IsRefusedInOneLineNamingTheFileAndTheVariable) {
  const std::string path = TempPath(std::string(GetParam().name) + ".mat");
  {
    MatWriter writer(path, MAT_FT_MAT5);
    GetParam().write(&writer);
  }
  Dataset d;
  const Status status = ReadDataFile(path, DataFileOptions(), &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), path + ": " + GetParam().message);
  EXPECT_EQ(status.message().find('\n'), std::string::npos);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadMatTest,
    ::testing::Values(
        BadMat{"OtherLength",
               [](MatWriter* w) {
                 w->AddDoubles("SA", {1.0, 2.0, 3.0});
                 w->AddDoubles("FY", {1.0, 2.0});
               },
               "variable 'FY' has 2 values, 'SA' 3"},
        BadMat{"Complex",
               [](MatWriter* w) {
                 w->AddDoubles("SA", {1.0, 2.0});
                 w->AddComplex("FY", {1.0, 2.0}, {0.5, 0.5});
               },
               "variable 'FY' (2x1 complex double) is complex, not a real channel vector"},
        BadMat{"Sparse", [](MatWriter* w) { w->AddSparseColumn("FY", 3); },
               "variable 'FY' (3x1 sparse) is sparse, not a channel vector"},
        BadMat{"Matrix", [](MatWriter* w) { w->AddMatrix("FY", 3, 2); },
               "variable 'FY' (3x2 double) is not a vector of values (1xN or Nx1, N > 0)"},
        BadMat{"Empty", [](MatWriter* w) { w->AddMatrix("FY", 0, 0); },
               "variable 'FY' (0x0 double) is not a vector of values (1xN or Nx1, N > 0)"},
        BadMat{"NoChannels", [](MatWriter* w) { w->AddText("tireid", "Hoosier"); },
               "no channels: no numeric vector variable (variables: tireid (1x7 char))"},
        BadMat{"ListNamesAMissingVariable",
               [](MatWriter* w) {
                 w->AddDoubles("SA", {1.0});
                 w->AddChannelList({"SA", "SR"}, {"deg", "SAE"});
               },
               "channel.name lists 'SR', which is no variable of the file"},
        BadMat{"ListOfUnevenLength",
               [](MatWriter* w) {
                 w->AddDoubles("SA", {1.0});
                 w->AddChannelList({"SA"}, {"deg", "N"});
               },
               "channel.units has 2 entries for 1 channel names"},
        BadMat{"ListNamesAString",
               [](MatWriter* w) {
                 w->AddText("tireid", "Hoosier");
                 w->AddChannelList({"tireid"}, {"none"});
               },
               "variable 'tireid' (1x7 char) is not numeric, not a channel vector"}),
    [](const ::testing::TestParamInfo<BadMat>& info) { return std::string(info.param.name); });

TEST(MatFileTest, AMatlab4FileOrAMissingOneIsRefused) {
  const std::string path = TempPath("v4.mat");
  {
    MatWriter writer(path, MAT_FT_MAT4);
    writer.AddDoubles("SA", {1.0, 2.0});
  }
  Dataset d;
  Status status = ReadMat(path, {}, &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_THAT(status.message(), HasSubstr("a MATLAB 4 file"));
  // What mat_fuzzer found: no MAT 5 header, and what matio read as a MAT 4
  // variable's name length, "-fil" (1818846765 bytes), it allocated; the
  // file is refused before matio sees it.
  WriteBytes(path, std::string("\0\0\0\0\x05\0AB 5.0 MAT-file Pl\0\0\x09\0\0\0\x18\0siat", 36));
  status = ReadMat(path, {}, &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), path + ": a MATLAB 4 file (or no MAT-file): tirefit reads the MAT 5, 7 and 7.3 forms");
  std::remove(path.c_str());
  status = ReadDataFile(path, DataFileOptions(), &d);
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_THAT(status.message(), StartsWith(path + ": cannot open: "));
}

// Two channels, a string and the channel list with their units.
void WriteSmallRun(const std::string& path, const Form& form) {
  MatWriter writer(path, form.version, form.compressed);
  writer.AddDoubles("SA", {-1.0, 0.0, 1.0});
  writer.AddDoubles("FY", {100.0, 0.0, -100.0});
  writer.AddText("tireid", "Hoosier");
  writer.AddChannelList({"SA", "FY"}, {"deg", "lb"});
}

// Every prefix of a file of each form is refused cleanly (never a crash or
// a hang), but for those that end where a variable does: a MAT 5 file of
// fewer variables, which reads as those. A MAT-file header before bytes
// that are no variables is refused too. A MAT 5 file with any one byte
// changed (x ^ 0x5A) is refused in one line, or reads what its bytes now
// say: compressed, zlib's check refuses any change to what it inflates to
// (the header's text and bits inflating ignores read the same); an
// uncompressed one has no check, so tirefit's walk of each variable's
// elements refuses a change to any tag, size, class, flag, dimension, name
// or field name (before the walk, matio hung on 11 of these 800 bytes and
// read wrong data on 34), and what is left are the bytes of a value, of a
// unit's text and of the struct's name `channel`, which read as changed:
// the expected data are then those bytes, read where matio wrote them (at
// the expected values' and texts' bytes in the file), and without
// `channel` the units are the TTC's SI defaults.
TEST(MatFileTest, TruncatedOrDamagedFilesAreRefusedWithoutACrash) {
  for (const Form& form : kForms) {
    SCOPED_TRACE(form.name);
    const std::string path = TempPath(std::string("whole_") + form.name);
    WriteSmallRun(path, form);
    const std::string whole = ReadBytes(path);
    ASSERT_GT(whole.size(), 128u);
    const std::string cut = TempPath(std::string("cut_") + form.name);
    const size_t step = form.version == MAT_FT_MAT73 ? 61 : 1;  // HDF5 files are larger
    Dataset expected;
    ASSERT_TRUE(ReadMat(path, {}, &expected).ok());
    int shorter_files = 0;
    for (size_t size = 0; size < whole.size(); size += step) {
      WriteBytes(cut, whole.substr(0, size));
      Dataset d;
      const Status status = ReadMat(cut, {}, &d);
      if (status.ok()) {
        ++shorter_files;
        ASSERT_EQ(form.version, MAT_FT_MAT5) << size;
        for (int j = 0; j < d.num_columns(); ++j) {
          ASSERT_EQ(d.column_names()[static_cast<size_t>(j)], expected.column_names()[static_cast<size_t>(j)]);
          ASSERT_EQ(d.column(j), expected.column(j)) << size;
        }
        continue;
      }
      ASSERT_EQ(status.code(), StatusCode::kInvalidInput) << size << " bytes: " << status.message();
      ASSERT_EQ(status.message().find('\n'), std::string::npos) << status.message();
    }
    // Cut after SA, after FY and after tireid (before the channel list).
    EXPECT_EQ(shorter_files, form.version == MAT_FT_MAT5 ? 3 : 0);
    // Where the uncompressed file holds the bytes no check covers (npos in
    // a compressed one, where they are inflated).
    const auto values_at = [&](int j) {
      return whole.find(std::string(reinterpret_cast<const char*>(expected.column(j).data()), 3 * sizeof(double)));
    };
    const size_t sa_at = values_at(0), fy_at = values_at(1);
    const size_t deg_at = whole.find("deg", 128), lb_at = whole.find("lb", 128);
    const size_t list_at = whole.find("channel", 128);
    if (form.version == MAT_FT_MAT5) {
      ASSERT_EQ(sa_at == std::string::npos, form.compressed);
    }
    for (size_t i = 0; form.version == MAT_FT_MAT5 && i < whole.size(); ++i) {
      std::string damaged = whole;
      damaged[i] = static_cast<char>(damaged[i] ^ 0x5A);
      WriteBytes(cut, damaged);
      Dataset d;
      const Status status = ReadMat(cut, {}, &d);
      if (!status.ok()) {
        ASSERT_EQ(status.code(), StatusCode::kInvalidInput) << i << ": " << status.message();
        ASSERT_THAT(status.message(), StartsWith(cut + ": ")) << i;
        ASSERT_EQ(status.message().find('\n'), std::string::npos) << i << ": " << status.message();
        continue;
      }
      std::vector<double> sa = expected.column(0), fy = expected.column(1);
      std::string deg = "deg", lb = "lb";
      if (sa_at != std::string::npos) {
        std::memcpy(sa.data(), damaged.data() + sa_at, 3 * sizeof(double));
        std::memcpy(fy.data(), damaged.data() + fy_at, 3 * sizeof(double));
        deg = damaged.substr(deg_at, 3);
        lb = damaged.substr(lb_at, 2);
      }
      const bool no_list = list_at != std::string::npos && i >= list_at && i < list_at + 7;
      ASSERT_EQ(d.column_names(), expected.column_names()) << i;
      ASSERT_EQ(d.column(0), sa) << i;
      ASSERT_EQ(d.column(1), fy) << i;
      ASSERT_EQ(d.unit(0), no_list ? "deg" : deg) << i;
      ASSERT_EQ(d.unit(1), no_list ? "N" : lb) << i;
    }
    std::string garbage = whole.substr(0, 128);
    for (int i = 0; i < 1000; ++i) garbage += static_cast<char>((i * 7919 + 13) % 251);
    WriteBytes(cut, garbage);
    Dataset d;
    EXPECT_EQ(ReadMat(cut, {}, &d).code(), StatusCode::kInvalidInput);
    std::remove(cut.c_str());
    std::remove(path.c_str());
  }
}

// The byte of an uncompressed file matio hung on, as docs/data.md recorded
// it: the size of the struct's field names ("name", "units": 16 bytes),
// its high byte changed (0x5A000010 bytes), is refused naming the variable
// and the element. The offsets are where matio lays the file out (xxd):
// the struct `channel` at byte 360, its field names' tag at 424.
TEST(MatFileTest, ADamagedFieldNamesSizeIsRefusedNamingItsByte) {
  const std::string path = TempPath("field_names.mat");
  WriteSmallRun(path, kForms[0]);
  std::string bytes = ReadBytes(path);
  ASSERT_EQ(bytes.substr(424, 8), std::string("\x01\0\0\0\x10\0\0\0", 8));  // miINT8, 16 bytes
  bytes[431] = static_cast<char>(bytes[431] ^ 0x5A);
  WriteBytes(path, bytes);
  Dataset d;
  const Status status = ReadMat(path, {}, &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), path + ": the variable at byte 360 is damaged: at byte 424, the field names: "
                                     "1509949456 bytes, past its parent's end at byte 800");
  std::remove(path.c_str());
}

// A MAT 5 data element, little-endian: type, byte count, data padded to 8
// bytes (the MAT-File Format).
std::string Mat5Element(uint32_t type, const std::string& data) {
  std::string element(8, '\0');
  const uint32_t words[2] = {type, static_cast<uint32_t>(data.size())};
  std::memcpy(element.data(), words, sizeof(words));
  return element + data + std::string((8 - data.size() % 8) % 8, '\0');
}
std::string Int32s(std::vector<int32_t> values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(int32_t));
}

// A struct without fields but of (2^31 - 1)^2 elements, written by hand
// (matio cannot write one): there is nothing in it to check, and the walk
// of its elements must not count through them (a version did: a hang).
TEST(MatFileTest, AStructOfNoFieldsAndManyElementsIsReadAtOnce) {
  const std::string path = TempPath("no_fields.mat");
  MatWriter(path, MAT_FT_MAT5).AddDoubles("SA", {1.0});
  const std::string many = Mat5Element(MAT_T_UINT32, Int32s({MAT_C_STRUCT, 0})) +
                           Mat5Element(MAT_T_INT32, Int32s({INT32_MAX, INT32_MAX})) +
                           Mat5Element(MAT_T_INT8, "s") + Mat5Element(MAT_T_INT32, Int32s({32})) +
                           Mat5Element(MAT_T_INT8, "");
  WriteBytes(path, ReadBytes(path) + Mat5Element(MAT_T_MATRIX, many));
  Dataset d;
  const Status status = ReadMat(path, {}, &d);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(d.column_names(), std::vector<std::string>{"SA"});
  std::remove(path.c_str());
}

TEST(MatFileTest, AMatlabObjectIsRefusedBeforeMatioReadsIt) {
  // A 272-byte file (the mat fuzzer's find) whose second variable is of
  // class 17 (an object) with an inner tag of 2 046 951 494 bytes: matio
  // allocated that much. Objects are refused by their array flags (byte
  // 216 of the file: the variable's tag at 208, then the flags' tag).
  const std::string path = std::string(TIREFIT_TEST_DATA_DIR) + "/mat/object-with-damaged-name.mat";
  Dataset d;
  const Status status = ReadMat(path, {}, &d);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), path + ": the variable at byte 208 is damaged: at byte 216, a MATLAB "
                                     "object or function handle (class 17), which tirefit does not read");
}

}  // namespace
}  // namespace tirefit
