#include "tirefit/io/mat_file.h"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>

#include <glog/logging.h>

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

uint32_t Word(const unsigned char* bytes, bool swapped) {
  return swapped ? (uint32_t{bytes[0]} << 24 | uint32_t{bytes[1]} << 16 | uint32_t{bytes[2]} << 8 | bytes[3])
                 : (uint32_t{bytes[3]} << 24 | uint32_t{bytes[2]} << 16 | uint32_t{bytes[1]} << 8 | bytes[0]);
}

// The bytes of MAT 5 data elements, read in order: a file's, or those a
// compressed variable inflates to. position() counts from the start of the
// file, or of the inflated bytes.
class Mat5Bytes {
 public:
  virtual ~Mat5Bytes() = default;
  // Reads the next `count` bytes into `out`, or skips them when `out` is
  // null; false when there are fewer.
  virtual bool Read(unsigned char* out, uint64_t count) = 0;
  uint64_t position() const { return position_; }

 protected:
  uint64_t position_ = 0;
};

// The bytes of an open file, from byte `position`.
class FileBytes : public Mat5Bytes {
 public:
  FileBytes(std::FILE* file, uint64_t position) : file_(file) {
    position_ = position;
    seeked_ = std::fseek(file_, static_cast<long>(position_), SEEK_SET) == 0;
  }
  bool Read(unsigned char* out, uint64_t count) override {
    position_ += count;
    if (out == nullptr) return seeked_ && std::fseek(file_, static_cast<long>(position_), SEEK_SET) == 0;
    return seeked_ && std::fread(out, 1, count, file_) == count;
  }

 private:
  std::FILE* file_;
  bool seeked_;
};

// What compressed variable `compressed` (a zlib stream) inflates to, as it
// inflates: matio reads a damaged one without a word, so EndsWhole checks
// that it ends, its Adler-32 checked.
class InflatedBytes : public Mat5Bytes {
 public:
  explicit InflatedBytes(std::string* compressed) {
    inflating_ = inflateInit(&stream_) == Z_OK;
    stream_.next_in = reinterpret_cast<Bytef*>(compressed->data());
    stream_.avail_in = static_cast<uInt>(compressed->size());
  }
  ~InflatedBytes() override { inflateEnd(&stream_); }
  InflatedBytes(const InflatedBytes&) = delete;
  InflatedBytes& operator=(const InflatedBytes&) = delete;

  bool Read(unsigned char* out, uint64_t count) override {
    while (count > 0) {
      if (!inflating_) return false;
      const uInt chunk = static_cast<uInt>(std::min<uint64_t>(count, out == nullptr ? sizeof(scratch_) : 1 << 30));
      stream_.next_out = out == nullptr ? scratch_ : out;
      stream_.avail_out = chunk;
      const int result = inflate(&stream_, Z_NO_FLUSH);
      const uInt got = chunk - stream_.avail_out;
      position_ += got;
      count -= got;
      if (out != nullptr) out += got;
      if (result != Z_OK) {  // the end, or damage (Z_BUF_ERROR: cut short)
        inflating_ = false;
        whole_ = result == Z_STREAM_END;
      }
    }
    return true;
  }
  // Whether the stream ends where its bytes have been read to, whole.
  bool EndsWhole() {
    unsigned char byte;
    return !Read(&byte, 1) && whole_;
  }
  // Whether zlib refused the stream (damage, or cut short) before its end.
  bool Damaged() const { return !inflating_ && !whole_; }

 private:
  z_stream stream_ = {};
  bool inflating_ = false;
  bool whole_ = false;
  Bytef scratch_[1 << 16];
};

// A data element's 8-byte tag (the MAT-File Format: a type and a number of
// bytes; or, in the small form, both in 16 bits and up to 4 bytes of data
// in the tag's second half).
struct Tag {
  uint64_t at = 0;   // where its tag begins
  uint32_t type = 0;
  uint64_t size = 0;  // bytes of data, without padding
  bool small = false;
  unsigned char small_data[4] = {};
  uint64_t end = 0;  // after its padding to 8 bytes
};

// The bytes one value of data type `type` takes in an array of class
// numeric, or in a char array when `text`; 0 for a type that cannot be.
uint64_t ValueWidth(uint32_t type, bool text) {
  switch (type) {
    case MAT_T_INT8: case MAT_T_UINT8: return 1;
    case MAT_T_INT16: case MAT_T_UINT16: return 2;
    case MAT_T_UTF8: return text ? 1 : 0;
    case MAT_T_UTF16: return text ? 2 : 0;
    case MAT_T_UTF32: return text ? 4 : 0;
    case MAT_T_INT32: case MAT_T_UINT32: case MAT_T_SINGLE: return text ? 0 : 4;
    case MAT_T_DOUBLE: case MAT_T_INT64: case MAT_T_UINT64: return text ? 0 : 8;
    default: return 0;
  }
}

// Checks the structure of a MAT 5 variable (an miMATRIX element: array
// flags, dimensions, name, then by class the values, the cells, or the
// struct's field-name length, names and fields, each element within its
// parent's bytes; the MAT-File Format, "miMATRIX Format") before matio
// reads it: matio trusts the sizes it reads, and on damage reads wrong data
// without a word, loops over billions of elements, or allocates gigabytes.
class Mat5Walk {
 public:
  Mat5Walk(Mat5Bytes* bytes, bool swapped) : bytes_(bytes), swapped_(swapped) {}

  // Checks the variable whose tag is next, which must end by byte `limit`.
  bool CheckVariable(uint64_t limit) {
    Tag matrix;
    if (!ReadTag(limit, "the variable", &matrix)) return false;
    if (matrix.type != MAT_T_MATRIX || matrix.small || matrix.size == 0) {
      return Fail(matrix.at, "an element of type " + std::to_string(matrix.type) + " and " +
                                 std::to_string(matrix.size) + " bytes, not an array (miMATRIX)");
    }
    return CheckArray(matrix, 0, true);
  }
  // Where (a byte of the file, or of the inflated bytes) and what is wrong.
  uint64_t error_at() const { return error_at_; }
  const std::string& error() const { return error_; }

 private:
  static constexpr int kMaxDepth = 32;  // cells in cells in ...: matio recurses too

  bool Fail(uint64_t at, const std::string& what) {
    error_at_ = at;
    error_ = what;
    return false;
  }

  // Reads the tag of element `what` (of small data, its data too), which
  // must end by byte `limit`.
  bool ReadTag(uint64_t limit, const std::string& what, Tag* element) {
    element->at = bytes_->position();
    unsigned char tag[8];
    if (limit < element->at + sizeof(tag)) {
      return Fail(element->at, what + ": no room for its tag (" + std::to_string(limit - element->at) +
                                   " bytes left of its parent)");
    }
    if (!bytes_->Read(tag, sizeof(tag))) return Fail(element->at, what + ": cut short");
    const uint32_t first = Word(tag, swapped_);
    element->small = (first >> 16) != 0;
    if (element->small) {
      element->type = first & 0xFFFF;
      element->size = first >> 16;
      std::memcpy(element->small_data, tag + 4, 4);
      element->end = element->at + sizeof(tag);
      if (element->size > 4) {
        return Fail(element->at, what + ": a small element of " + std::to_string(element->size) +
                                     " bytes (at most 4)");
      }
      return true;
    }
    element->type = first;
    element->size = Word(tag + 4, swapped_);
    element->end = element->at + sizeof(tag) + (element->size + 7) / 8 * 8;
    if (element->end > limit) {
      return Fail(element->at, what + ": " + std::to_string(element->size) + " bytes, past its " +
                                   "parent's end at byte " + std::to_string(limit));
    }
    return true;
  }

  // Reads a tag that must be of type `type` (and, unless `size` is 0, of
  // `size` bytes).
  bool ReadTagOf(uint64_t limit, const std::string& what, uint32_t type, uint64_t size, Tag* element) {
    if (!ReadTag(limit, what, element)) return false;
    if (element->type != type || (size != 0 && element->size != size)) {
      return Fail(element->at, what + ": an element of type " + std::to_string(element->type) + " and " +
                                   std::to_string(element->size) + " bytes, not of type " + std::to_string(type) +
                                   (size != 0 ? " and " + std::to_string(size) + " bytes" : ""));
    }
    return true;
  }

  // Reads `count` bytes of `element`'s data from byte `offset` of it.
  bool ReadData(const Tag& element, uint64_t offset, uint64_t count, unsigned char* out) {
    if (element.small) {
      std::memcpy(out, element.small_data + offset, count);
      return true;
    }
    return bytes_->Read(out, count) || Fail(element.at, "the element: cut short");
  }
  bool ReadWord(const Tag& element, uint64_t offset, uint32_t* value) {
    unsigned char word[4];
    if (!ReadData(element, offset, 4, word)) return false;
    *value = Word(word, swapped_);
    return true;
  }

  // Skips to the end of `element` (what is left of its data, its padding).
  bool SkipTo(const Tag& element) {
    return bytes_->Read(nullptr, element.end - bytes_->position()) || Fail(element.at, "the element: cut short");
  }

  // Checks that text `what` of `element` (a name) holds no NUL, and that a
  // variable's is not empty.
  bool CheckName(const Tag& element, const std::string& what, bool required) {
    if (required && element.size == 0) return Fail(element.at, what + ": empty");
    unsigned char chunk[64];
    for (uint64_t offset = 0; offset < element.size; offset += sizeof(chunk)) {
      const uint64_t count = std::min<uint64_t>(sizeof(chunk), element.size - offset);
      if (!ReadData(element, offset, count, chunk)) return false;
      if (std::memchr(chunk, 0, count) != nullptr) return Fail(element.at, what + ": holds a NUL byte");
    }
    return SkipTo(element);
  }

  // Checks the values element `what` of an array of `count` values:
  // numeric, or text (a char array's) when `text`.
  bool CheckValues(uint64_t limit, const std::string& what, uint64_t count, bool text) {
    Tag values;
    if (!ReadTag(limit, what, &values)) return false;
    const uint64_t width = ValueWidth(values.type, text);
    if (width == 0) {
      return Fail(values.at, what + ": of type " + std::to_string(values.type) + ", not " +
                                 (text ? "text" : "numbers"));
    }
    const bool utf8 = values.type == MAT_T_UTF8;  // 1 to 4 bytes a character
    const bool fits = utf8 ? values.size >= count && values.size / 4 <= count
                           : values.size % width == 0 && values.size / width == count;
    if (!fits) {
      return Fail(values.at, what + ": " + std::to_string(values.size) + " bytes for the " +
                                 std::to_string(count) + " values the dimensions say");
    }
    return SkipTo(values);
  }

  // Checks a field of a struct or a cell of a cell array: an array without
  // a name, or an empty element ([]).
  bool CheckNested(uint64_t limit, int depth) {
    Tag matrix;
    if (!ReadTagOf(limit, "the field or cell", MAT_T_MATRIX, 0, &matrix)) return false;
    if (matrix.small) return Fail(matrix.at, "the field or cell: a small element");
    return matrix.size == 0 || CheckArray(matrix, depth + 1, false);
  }

  // Checks the contents of array `matrix`, `depth` arrays deep; a variable
  // (`named`) has a name.
  bool CheckArray(const Tag& matrix, int depth, bool named) {
    if (depth > kMaxDepth) return Fail(matrix.at, "arrays nest more than " + std::to_string(kMaxDepth) + " deep");
    const uint64_t end = matrix.at + 8 + matrix.size;
    Tag flags, dims, name;
    uint32_t flag_word, nzmax;
    if (!ReadTagOf(end, "the array flags", MAT_T_UINT32, 8, &flags) || !ReadWord(flags, 0, &flag_word) ||
        !ReadWord(flags, 4, &nzmax)) {
      return false;
    }
    const uint32_t class_type = flag_word & 0xFF;
    const bool complex = (flag_word & 0x0800) != 0;
    if (class_type < MAT_C_CELL || class_type > MAT_C_OPAQUE || (flag_word & 0xF100) != 0) {  // bytes 2, 3: undefined
      return Fail(flags.at, "the array flags (" + std::to_string(flag_word) + "): no class and flags");
    }
    if (!SkipTo(flags)) return false;
    if (class_type == MAT_C_OPAQUE || class_type == MAT_C_FUNCTION) {
      return SkipTo(matrix);  // no dimensions: nothing tirefit reads, only their bounds checked
    }
    if (!ReadTagOf(end, "the dimensions", MAT_T_INT32, 0, &dims)) return false;
    if (dims.small || dims.size < 8 || dims.size % 4 != 0) {
      return Fail(dims.at, "the dimensions: " + std::to_string(dims.size) + " bytes, not 2 or more int32");
    }
    uint64_t count = 1;
    for (uint64_t offset = 0; offset < dims.size; offset += 4) {
      uint32_t dim;
      if (!ReadWord(dims, offset, &dim)) return false;
      if (dim > INT32_MAX || __builtin_mul_overflow(count, uint64_t{dim}, &count)) {
        return Fail(dims.at, "a dimension (" + std::to_string(dim) + "): negative or too large");
      }
    }
    if (!SkipTo(dims) || !ReadTagOf(end, "the name", MAT_T_INT8, 0, &name) ||
        !CheckName(name, "the name", named)) {
      return false;
    }
    bool ok = true;
    switch (class_type) {
      case MAT_C_CHAR:
        ok = CheckValues(end, "the text", count, true) &&
             (!complex || CheckValues(end, "the imaginary part", count, true));
        break;
      case MAT_C_CELL:
        for (uint64_t i = 0; ok && i < count; ++i) ok = CheckNested(end, depth);
        break;
      case MAT_C_STRUCT:
      case MAT_C_OBJECT:
        ok = CheckStruct(end, count, class_type == MAT_C_OBJECT, depth);
        break;
      case MAT_C_SPARSE:
        ok = CheckSparse(end, nzmax, complex);
        break;
      default:  // numeric
        ok = CheckValues(end, "the values", count, false) &&
             (!complex || CheckValues(end, "the imaginary part", count, false));
    }
    if (!ok) return false;
    if (bytes_->position() != end) {
      return Fail(bytes_->position(), std::to_string(end - bytes_->position()) +
                                          " bytes follow the array's data, before its end at byte " +
                                          std::to_string(end));
    }
    return SkipTo(matrix);
  }

  // Checks a struct's (an object's: after its class name) field-name
  // length, its field names, and the fields of its `count` elements.
  bool CheckStruct(uint64_t end, uint64_t count, bool object, int depth) {
    Tag class_name, length, names;
    if (object && (!ReadTagOf(end, "the class name", MAT_T_INT8, 0, &class_name) ||
                   !CheckName(class_name, "the class name", true))) {
      return false;
    }
    uint32_t width;
    if (!ReadTagOf(end, "the field-name length", MAT_T_INT32, 4, &length) || !ReadWord(length, 0, &width)) {
      return false;
    }
    if (width == 0 || width > INT32_MAX) {
      return Fail(length.at, "the field-name length: " + std::to_string(width));
    }
    if (!SkipTo(length) || !ReadTagOf(end, "the field names", MAT_T_INT8, 0, &names)) return false;
    if (names.size % width != 0) {
      return Fail(names.at, "the field names: " + std::to_string(names.size) + " bytes, not names of " +
                                std::to_string(width) + " bytes each");
    }
    const uint64_t fields = names.size / width;
    std::string field(width, '\0');
    for (uint64_t i = 0; i < fields; ++i) {
      if (!ReadData(names, i * width, width, reinterpret_cast<unsigned char*>(field.data()))) return false;
      if (field[0] == '\0' || field.find('\0') == std::string::npos) {
        return Fail(names.at, "field name " + std::to_string(i + 1) + ": empty or not ended by a NUL");
      }
    }
    if (!SkipTo(names)) return false;
    for (uint64_t i = 0; fields > 0 && i < count; ++i) {  // no fields: nothing to count through
      for (uint64_t f = 0; f < fields; ++f) {
        if (!CheckNested(end, depth)) return false;
      }
    }
    return true;
  }

  // Checks a sparse array's row indices, column starts and values: their
  // elements and bounds (tirefit refuses a sparse channel unread).
  bool CheckSparse(uint64_t end, uint32_t nzmax, bool complex) {
    Tag part;
    for (const char* what : {"the row indices", "the column starts"}) {
      if (!ReadTag(end, what, &part) || !SkipTo(part)) return false;
      if ((part.type != MAT_T_INT32 && part.type != MAT_T_UINT32) || part.size % 4 != 0) {
        return Fail(part.at, std::string(what) + ": no 32-bit integers");
      }
    }
    if (!ReadTag(end, "the values", &part) || !SkipTo(part)) return false;
    const uint64_t width = ValueWidth(part.type, false);
    if (width == 0 || part.size % width != 0 || part.size / width > nzmax) {
      return Fail(part.at, "the values: not up to nzmax (" + std::to_string(nzmax) + ") numbers");
    }
    return !complex || (ReadTag(end, "the imaginary part", &part) && SkipTo(part));
  }

  Mat5Bytes* bytes_;
  bool swapped_;
  uint64_t error_at_ = 0;
  std::string error_;
};

// Checks that the top-level data elements of MAT 5 / 7 file `path` (a
// 128-byte header, then elements of an 8-byte tag, type and size, and
// their bytes, padded to 8 unless compressed) end where the file does,
// that each compressed one inflates whole, and that each variable's
// structure, inflated or not, holds together (Mat5Walk): matio stops at a
// truncated element without a word, and the variables after it (the
// `channel` list with the units, say) would be missing.
Status CheckMat5Elements(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (file == nullptr) return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  unsigned char header[128];
  if (std::fread(header, 1, sizeof(header), file.get()) != sizeof(header) ||
      (header[126] != 'I' && header[126] != 'M')) {
    return Status::InvalidInput(path + ": the MAT-file header is truncated or damaged");
  }
  const bool swapped = header[126] == 'M';  // "MI": written big-endian
  if (std::fseek(file.get(), 0, SEEK_END) != 0) return Status::IoError(path + ": cannot seek");
  const uint64_t size = static_cast<uint64_t>(std::ftell(file.get()));
  uint64_t position = sizeof(header);
  while (position < size) {
    unsigned char tag[8];
    if (std::fseek(file.get(), static_cast<long>(position), SEEK_SET) != 0 ||
        std::fread(tag, 1, sizeof(tag), file.get()) != sizeof(tag)) {
      return Status::InvalidInput(path + ": truncated: " + std::to_string(size - position) +
                                  " bytes after the last variable, where a variable begins");
    }
    const uint32_t type = Word(tag, swapped);
    const uint64_t bytes = Word(tag + 4, swapped);
    const uint64_t end = position + sizeof(tag) + (type == MAT_T_COMPRESSED ? bytes : (bytes + 7) / 8 * 8);
    if (end > size) {
      return Status::InvalidInput(path + ": truncated: the variable at byte " + std::to_string(position) +
                                  " needs " + std::to_string(end - position) + " bytes, the file has " +
                                  std::to_string(size - position) + " more");
    }
    const std::string where = path + ": the " + (type == MAT_T_COMPRESSED ? "compressed " : "") +
                              "variable at byte " + std::to_string(position) + " is damaged";
    if (type == MAT_T_COMPRESSED) {
      std::string compressed(bytes, '\0');
      if (std::fread(compressed.data(), 1, compressed.size(), file.get()) != compressed.size()) {
        return Status::IoError(path + ": cannot read: " + std::strerror(errno));
      }
      InflatedBytes inflated(&compressed);
      Mat5Walk walk(&inflated, swapped);
      const bool holds = walk.CheckVariable(UINT64_MAX);
      if (inflated.Damaged() || (holds && !inflated.EndsWhole())) {
        return Status::InvalidInput(where + " (it does not inflate whole)");
      }
      if (!holds) {
        return Status::InvalidInput(where + ": at byte " + std::to_string(walk.error_at()) + " of it inflated, " +
                                    walk.error());
      }
    } else {
      FileBytes variable(file.get(), position);
      Mat5Walk walk(&variable, swapped);
      if (!walk.CheckVariable(end)) {
        return Status::InvalidInput(where + ": at byte " + std::to_string(walk.error_at()) + ", " + walk.error());
      }
    }
    position = end;
  }
  return Status::Ok();
}

// Whether the first `size` bytes of a file, `header`, are a MAT 5 / 7 or
// 7.3 file's header: at bytes 124 to 127, where matio looks, the version
// (0x0100; 0x0200 for 7.3) and the byte-order mark ("IM", or "MI" when
// written big-endian).
bool HasMat5Header(const unsigned char* header, size_t size) {
  if (size < 128 || (header[126] != 'I' && header[126] != 'M') || header[127] != (header[126] == 'I' ? 'M' : 'I')) {
    return false;
  }
  const unsigned version = header[126] == 'I' ? header[124] | header[125] << 8 : header[124] << 8 | header[125];
  return version == 0x0100 || version == 0x0200;
}

// Whether `header` begins as a MAT 4 file's first variable does: its type
// MOPT as a decimal number, little- or big-endian (M 0-4: the byte order;
// O 0; P 0-5: the precision; T 0-2: full, text or sparse).
bool LooksLikeMat4(const unsigned char* header, size_t size) {
  if (size < 20) return false;
  for (const bool swapped : {false, true}) {
    const uint32_t type = Word(header, swapped);
    if (type < 5000 && type / 100 % 10 == 0 && type / 10 % 10 <= 5 && type % 10 <= 2) return true;
  }
  return false;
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
