// The structure of MAT 5 / 7 files, checked before matio reads them
// (mat5_structure.h).

#include "io/mat5_structure.h"

#include <zlib.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "io/matio_library.h"

namespace tirefit {
namespace {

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
      // A MATLAB object or function handle: matio allocates whatever the
      // tags inside say (the fuzzer took 2 GB from a 272-byte file), in a
      // layout of its own, and no rig channel is one.
      return Fail(flags.at, "a MATLAB object or function handle (class " + std::to_string(class_type) +
                                "), which tirefit does not read");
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

}  // namespace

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

bool HasMat5Header(const unsigned char* header, size_t size) {
  if (size < 128 || (header[126] != 'I' && header[126] != 'M') || header[127] != (header[126] == 'I' ? 'M' : 'I')) {
    return false;
  }
  const unsigned version = header[126] == 'I' ? header[124] | header[125] << 8 : header[124] << 8 | header[125];
  return version == 0x0100 || version == 0x0200;
}

bool LooksLikeMat4(const unsigned char* header, size_t size) {
  if (size < 20) return false;
  for (const bool swapped : {false, true}) {
    const uint32_t type = Word(header, swapped);
    if (type < 5000 && type / 100 % 10 == 0 && type / 10 % 10 <= 5 && type % 10 <= 2) return true;
  }
  return false;
}

}  // namespace tirefit
