#include "tirefit/io/mat_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>

#include <glog/logging.h>

#include "io/mat5_structure.h"
#include "io/matio_library.h"
#include "tirefit/io/ttc_file.h"

namespace tirefit {
namespace {

// matio's functions: ReadMat has loaded them (LoadMatio) before any use.
const MatioLibrary& Matio() {
  std::string error;
  const MatioLibrary* library = LoadMatio(&error);
  CHECK(library != nullptr) << "matio used before ReadMat loaded it: " << error;
  return *library;
}

struct MatCloser {
  void operator()(mat_t* mat) const { Matio().Close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const { Matio().VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

// matio, and the serial HDF5 it reads 7.3 files with, keep global state and
// are not thread-safe: one read at a time.
std::mutex& MatioMutex() {
  static std::mutex mutex;
  return mutex;
}

// The first error matio reported since the last ClearComplaint (under the
// lock): matio returns a variable whose data it could not read in full (a
// truncated file) and says so only in its log.
std::string& Complaint() {
  static std::string complaint;
  return complaint;
}

void ClearComplaint() { Complaint().clear(); }

// matio's log (and HDF5's error stacks, which HDF5 would print itself
// unless matio's logging is set up): errors are kept for ReadMat's
// messages, nothing is printed.
void KeepComplaint(int level, char* message) {
  if ((level & (MATIO_LOG_LEVEL_ERROR | MATIO_LOG_LEVEL_CRITICAL)) == 0 || message == nullptr) return;
  if (!Complaint().empty()) return;
  const std::string text = message;
  Complaint() = text.substr(0, text.find('\n'));  // HDF5's stacks: their first line
}

void InstallLog() {
  static std::once_flag once;
  std::call_once(once, [] { Matio().LogInitFunc("tirefit", KeepComplaint); });
}

// " (matio: COMPLAINT)", or "".
std::string ComplaintSuffix() { return Complaint().empty() ? "" : " (matio: " + Complaint() + ")"; }

const char* ClassName(matio_classes class_type) {
  switch (class_type) {
    case MAT_C_DOUBLE: return "double";
    case MAT_C_SINGLE: return "single";
    case MAT_C_INT8: return "int8";
    case MAT_C_UINT8: return "uint8";
    case MAT_C_INT16: return "int16";
    case MAT_C_UINT16: return "uint16";
    case MAT_C_INT32: return "int32";
    case MAT_C_UINT32: return "uint32";
    case MAT_C_INT64: return "int64";
    case MAT_C_UINT64: return "uint64";
    case MAT_C_CHAR: return "char";
    case MAT_C_CELL: return "cell";
    case MAT_C_STRUCT: return "struct";
    case MAT_C_SPARSE: return "sparse";
    case MAT_C_OBJECT: return "object";
    case MAT_C_FUNCTION: return "function handle";
    case MAT_C_OPAQUE: return "opaque object";
    case MAT_C_EMPTY: return "empty";
  }
  return "unknown";
}

bool IsNumeric(const matvar_t& var) {
  return var.class_type >= MAT_C_DOUBLE && var.class_type <= MAT_C_UINT64;
}

// "1x4 double", as MATLAB's whos shows a variable.
std::string Description(const matvar_t& var) {
  std::string shape;
  for (int d = 0; var.dims != nullptr && d < var.rank; ++d) shape += (d == 0 ? "" : "x") + std::to_string(var.dims[d]);
  return shape + " " + (var.isComplex ? "complex " : "") + ClassName(var.class_type);
}

std::string NameOf(const matvar_t& var) { return var.name == nullptr ? "" : var.name; }

// The number of elements of a 1xN or Nx1 variable; 0 for any other shape.
size_t VectorLength(const matvar_t& var) {
  if (var.rank != 2 || var.dims == nullptr) return 0;
  return var.dims[0] == 1 || var.dims[1] == 1 ? var.dims[0] * var.dims[1] : 0;
}

// Refuses a numeric variable that cannot be a channel: complex, sparse, a
// matrix, empty.
Status CheckChannelShape(const std::string& path, const matvar_t& var) {
  const std::string where = path + ": variable '" + NameOf(var) + "' (" + Description(var) + ")";
  if (var.class_type == MAT_C_SPARSE) return Status::InvalidInput(where + " is sparse, not a channel vector");
  if (!IsNumeric(var)) return Status::InvalidInput(where + " is not numeric, not a channel vector");
  if (var.isComplex) return Status::InvalidInput(where + " is complex, not a real channel vector");
  if (VectorLength(var) == 0) {
    return Status::InvalidInput(where + " is not a vector of values (1xN or Nx1, N > 0)");
  }
  return Status::Ok();
}

// Copies the `count` values of type T of `var` to `values`; false when its
// data are not `count` values of that type.
template <typename T>
bool CopyValues(const matvar_t& var, size_t count, std::vector<double>* values) {
  if (var.data == nullptr || var.data_size != static_cast<int>(sizeof(T)) ||
      var.nbytes != count * sizeof(T)) {
    return false;
  }
  const T* typed = static_cast<const T*>(var.data);
  values->assign(typed, typed + count);
  return true;
}

// The values of numeric vector `var` (read with its data) as doubles;
// false when its data are missing or of another size.
bool ValuesOf(const matvar_t& var, std::vector<double>* values) {
  const size_t count = VectorLength(var);
  switch (var.class_type) {
    case MAT_C_DOUBLE: return CopyValues<double>(var, count, values);
    case MAT_C_SINGLE: return CopyValues<float>(var, count, values);
    case MAT_C_INT8: return CopyValues<int8_t>(var, count, values);
    case MAT_C_UINT8: return CopyValues<uint8_t>(var, count, values);
    case MAT_C_INT16: return CopyValues<int16_t>(var, count, values);
    case MAT_C_UINT16: return CopyValues<uint16_t>(var, count, values);
    case MAT_C_INT32: return CopyValues<int32_t>(var, count, values);
    case MAT_C_UINT32: return CopyValues<uint32_t>(var, count, values);
    case MAT_C_INT64: return CopyValues<int64_t>(var, count, values);
    case MAT_C_UINT64: return CopyValues<uint64_t>(var, count, values);
    default: return false;
  }
}

// Appends code point `c` (< 0x10000) to `text` in UTF-8.
void AppendUtf8(uint32_t c, std::string* text) {
  if (c < 0x80) {
    *text += static_cast<char>(c);
  } else if (c < 0x800) {
    *text += static_cast<char>(0xC0 | (c >> 6));
    *text += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    *text += static_cast<char>(0xE0 | (c >> 12));
    *text += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    *text += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// The text of a char row (1xN, or 0x0 for ''), stored as UTF-8 (what
// scipy writes) or UTF-16 (MATLAB); false for anything else.
bool TextOf(const matvar_t* var, std::string* text) {
  text->clear();
  if (var == nullptr || var->class_type != MAT_C_CHAR || var->rank != 2 || var->dims == nullptr) {
    return false;
  }
  const size_t count = var->dims[0] * var->dims[1];
  if (count == 0) return true;
  if (var->dims[0] != 1 || var->data == nullptr) return false;
  switch (var->data_type) {
    case MAT_T_UTF8:
    case MAT_T_UINT8:
    case MAT_T_INT8:
      if (var->nbytes < count) return false;
      text->assign(static_cast<const char*>(var->data), count);
      return true;
    case MAT_T_UTF16:
    case MAT_T_UINT16:
      if (var->nbytes < 2 * count) return false;
      for (size_t i = 0; i < count; ++i) AppendUtf8(static_cast<const uint16_t*>(var->data)[i], text);
      return true;
    default:
      return false;
  }
}

// Element `index` of the cell array or struct `var` whose `count` elements
// (fields) matio read, or nullptr; checked against what matio allocated,
// which a damaged file can make fewer than its dims say (matio's own
// accessors would read past them).
matvar_t* Element(const matvar_t& var, size_t count, size_t index) {
  if (var.data == nullptr || index >= count || var.nbytes < count * sizeof(matvar_t*)) return nullptr;
  return static_cast<matvar_t* const*>(var.data)[index];
}

// Field `field` of the 1x1 struct `list`, or nullptr.
matvar_t* FieldOf(const matvar_t& list, const char* field) {
  const size_t count = Matio().VarGetNumberOfFields(const_cast<matvar_t*>(&list));
  char* const* names = Matio().VarGetStructFieldnames(&list);
  if (VectorLength(list) != 1 || names == nullptr) return nullptr;
  for (size_t i = 0; i < count; ++i) {
    if (names[i] != nullptr && std::strcmp(names[i], field) == 0) return Element(list, count, i);
  }
  return nullptr;
}

// The strings of cell array field `field` of struct `list` (the TTC
// channel list), into `texts`.
Status ReadTextCells(const std::string& path, const matvar_t& list, const char* field,
                     std::vector<std::string>* texts) {
  const std::string where = path + ": channel." + field;
  const matvar_t* cells = FieldOf(list, field);
  if (cells == nullptr) return Status::InvalidInput(where + ": no such field in the struct 'channel'");
  if (cells->class_type != MAT_C_CELL || VectorLength(*cells) == 0) {
    return Status::InvalidInput(where + " (" + Description(*cells) +
                                ") is not a cell array of strings");
  }
  const size_t count = VectorLength(*cells);
  texts->resize(count);
  for (size_t i = 0; i < count; ++i) {
    if (!TextOf(Element(*cells, count, i), &(*texts)[i])) {
      return Status::InvalidInput(where + "{" + std::to_string(i + 1) + "} is not a string");
    }
  }
  return Status::Ok();
}

// A file's channels in order, each with its unit and where that came from.
struct Channel {
  std::string name;
  std::string unit;
  std::string unit_origin;
};

const std::string* DefaultUnit(const std::string& name) {
  for (const auto& [channel, unit] : MatDefaultUnits()) {
    if (channel == name) return &unit;
  }
  return nullptr;
}

// The channels of `variables` (the file's, without data): those the struct
// `channel` lists when the file has one, else every numeric variable.
Status FindChannels(mat_t* mat, const std::string& path, const std::vector<MatVar>& variables,
                    std::vector<Channel>* channels) {
  const auto list_info = std::find_if(variables.begin(), variables.end(), [](const MatVar& var) {
    return NameOf(*var) == "channel" && var->class_type == MAT_C_STRUCT;
  });
  if (list_info == variables.end()) {
    for (const MatVar& var : variables) {
      if (!IsNumeric(*var) && var->class_type != MAT_C_SPARSE) continue;
      const std::string* unit = DefaultUnit(NameOf(*var));
      channels->push_back({NameOf(*var), unit == nullptr ? "" : *unit,
                           path + ": TTC SI unit (the file has no channel.units)"});
    }
    return Status::Ok();
  }
  ClearComplaint();
  MatVar list(Matio().VarRead(mat, "channel"));
  if (list == nullptr || list->class_type != MAT_C_STRUCT || !Complaint().empty()) {
    return Status::InvalidInput(path + ": the struct 'channel' cannot be read, the file is "
                                       "truncated or damaged" + ComplaintSuffix());
  }
  std::vector<std::string> names, units;
  Status status = ReadTextCells(path, *list, "name", &names);
  if (status.ok()) status = ReadTextCells(path, *list, "units", &units);
  if (!status.ok()) return status;
  if (units.size() != names.size()) {
    return Status::InvalidInput(path + ": channel.units has " + std::to_string(units.size()) +
                                " entries for " + std::to_string(names.size()) + " channel names");
  }
  for (size_t i = 0; i < names.size(); ++i) {
    channels->push_back({names[i], units[i], path + ": channel.units{" + std::to_string(i + 1) + "}"});
  }
  return Status::Ok();
}

const matvar_t* FindVariable(const std::vector<MatVar>& variables, const std::string& name) {
  for (const MatVar& var : variables) {
    if (NameOf(*var) == name) return var.get();
  }
  return nullptr;
}

bool Kept(const std::vector<std::string>& columns, const std::string& name) {
  return columns.empty() || std::find(columns.begin(), columns.end(), name) != columns.end();
}

// Opens `path` for matio: kIoError as ReadFileToString words it for a
// missing file or a directory, kInvalidInput for what matio cannot read.
Status OpenMat(const std::string& path, MatFile* mat) {
  struct stat info;
  if (stat(path.c_str(), &info) != 0) {
    return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) return Status::IoError(path + ": is a directory, not a file");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  unsigned char header[128];
  const size_t read = std::fread(header, 1, sizeof(header), file);
  std::fclose(file);
  // Without a MAT 5 / 7.3 header matio tries the file as MAT 4, whose first
  // variable's name length it allocates unchecked.
  const Status v4 = Status::InvalidInput(path + ": a MATLAB 4 file (or no MAT-file): tirefit reads the "
                                                "MAT 5, 7 and 7.3 forms");
  if (!HasMat5Header(header, read)) {
    return LooksLikeMat4(header, read) ? v4 : Status::InvalidInput(path + ": not a MATLAB .mat file that can be "
                                                                          "read (no MAT 5, 7 or 7.3 header, or a "
                                                                          "damaged one)");
  }
  mat->reset(Matio().Open(path.c_str(), MAT_ACC_RDONLY));
  if (*mat == nullptr) {
    return Status::InvalidInput(path + ": not a MATLAB .mat file that can be read (no MAT 5, 7 or 7.3 "
                                       "header, or a damaged one)");
  }
  switch (Matio().GetVersion(mat->get())) {
    case MAT_FT_MAT5: return CheckMat5Elements(path);
    case MAT_FT_MAT73: return Status::Ok();  // HDF5 checks the file's length itself
    default: return v4;
  }
}

// ReadMat under the lock.
Status ReadMatLocked(const std::string& path, const std::vector<std::string>& columns,
                     Dataset* dataset) {
  ClearComplaint();
  MatFile mat;
  Status status = OpenMat(path, &mat);
  if (!status.ok()) return status;
  std::vector<MatVar> variables;
  while (matvar_t* var = Matio().VarReadNextInfo(mat.get())) variables.emplace_back(var);
  if (!Complaint().empty()) {
    return Status::InvalidInput(path + ": the file is truncated or damaged after " +
                                std::to_string(variables.size()) + " variables" + ComplaintSuffix());
  }
  std::vector<Channel> channels;
  status = FindChannels(mat.get(), path, variables, &channels);
  if (!status.ok()) return status;
  if (channels.empty()) {
    std::string names;
    for (const MatVar& var : variables) {
      names += (names.empty() ? "" : ", ") + NameOf(*var) + " (" + Description(*var) + ")";
    }
    return Status::InvalidInput(path + ": no channels: no numeric vector variable (variables: " +
                                (names.empty() ? "none" : names) + ")");
  }
  const matvar_t* first = nullptr;
  for (const Channel& channel : channels) {
    const matvar_t* var = FindVariable(variables, channel.name);
    if (var == nullptr) {
      return Status::InvalidInput(path + ": channel.name lists '" + channel.name +
                                  "', which is no variable of the file");
    }
    status = CheckChannelShape(path, *var);
    if (!status.ok()) return status;
    if (first == nullptr) first = var;
    if (VectorLength(*var) != VectorLength(*first)) {
      return Status::InvalidInput(path + ": variable '" + channel.name + "' has " +
                                  std::to_string(VectorLength(*var)) + " values, '" + NameOf(*first) +
                                  "' " + std::to_string(VectorLength(*first)));
    }
  }
  Dataset result(path, 1);
  for (const Channel& channel : channels) {
    if (!Kept(columns, channel.name)) continue;
    ClearComplaint();
    MatVar var(Matio().VarRead(mat.get(), channel.name.c_str()));
    std::vector<double> values;
    if (var == nullptr || !Complaint().empty() || VectorLength(*var) != VectorLength(*first) ||
        !ValuesOf(*var, &values)) {
      return Status::InvalidInput(path + ": the values of variable '" + channel.name +
                                  "' cannot be read, the file is truncated or damaged" +
                                  ComplaintSuffix());
    }
    status = result.AddColumn(channel.name, std::move(values));
    if (!status.ok()) return status;
    result.SetUnit(result.num_columns() - 1, channel.unit, channel.unit_origin);
  }
  std::vector<std::string> names;
  for (const Channel& channel : channels) names.push_back(channel.name);
  result.set_file_column_names(std::move(names));  // kept or not, for messages
  result.set_axes(Axes::kSae);
  result.set_format("MAT");
  result.set_variable_columns(TtcVariableColumns());
  *dataset = std::move(result);
  return Status::Ok();
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& MatDefaultUnits() {
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"ET", "s"},          {"V", "kph"},       {"N", "rpm"},       {"SA", "deg"},
      {"IA", "deg"},        {"RL", "cm"},       {"RE", "cm"},       {"P", "kPa"},
      {"FX", "N"},          {"FY", "N"},        {"FZ", "N"},        {"MX", "N-m"},
      {"MZ", "N-m"},        {"NFX", "unitless"}, {"NFY", "unitless"}, {"RST", "deg C"},
      {"TSTI", "deg C"},    {"TSTC", "deg C"},  {"TSTO", "deg C"},  {"AMBTMP", "deg C"},
      {"SR", "SAE"}};
  return units;
}

Status ReadMat(const std::string& path, const std::vector<std::string>& columns, Dataset* dataset) {
  std::lock_guard<std::mutex> lock(MatioMutex());
  std::string error;
  if (LoadMatio(&error) == nullptr) {
    return Status::IoError(path + ": reading a .mat file needs matio (Debian: libmatio11): " + error);
  }
  InstallLog();
  return ReadMatLocked(path, columns, dataset);
}

bool LooksLikeMat(std::string_view bytes) {
  return bytes.substr(0, 19) == "MATLAB 5.0 MAT-file" || bytes.substr(0, 19) == "MATLAB 7.3 MAT-file";
}

}  // namespace tirefit
