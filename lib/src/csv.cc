#include "tirefit/csv.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "tirefit/file_io.h"
#include "numbers.h"

namespace tirefit {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t'; }
bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }
// Bytes that never belong in a text CSV: C0 controls other than tab and the
// line ends, and DEL.
bool IsControl(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f;
}

std::string Quote(std::string_view text) {
  std::string shown;
  for (char c : text.substr(0, 40)) {
    if (IsControl(static_cast<unsigned char>(c))) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\x%02x", static_cast<unsigned char>(c));
      shown += buffer;
    } else {
      shown += c;
    }
  }
  if (text.size() > 40) shown += "...";
  return "'" + shown + "'";
}

// One cell of a line: its text (unquoted) and where it started.
struct Field {
  std::string_view text;
  int64_t column = 0;       // 1-based byte column of the cell's first character
  std::string unquoted;     // storage when the cell was quoted
};

// Scans a CSV text line by line. Positions are tracked so that every error
// names "source:line:column".
class CsvScanner {
 public:
  CsvScanner(const std::string& text, const std::string& source)
      : text_(text), source_(source) {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // UTF-8 BOM
    line_begin_ = pos_;
  }

  int64_t line() const { return line_; }
  // 1-based column of the current position.
  int64_t column() const { return Column(pos_); }
  bool AtEnd() const { return pos_ >= text_.size(); }
  // True when the rest of the text is only line ends and blanks.
  bool RestIsBlank() const {
    return std::all_of(text_.begin() + static_cast<std::ptrdiff_t>(pos_), text_.end(),
                       [](char c) { return IsBlank(c) || IsLineEnd(c); });
  }
  // True when the current line holds nothing but blanks.
  bool LineIsBlank() const {
    size_t p = pos_;
    while (p < text_.size() && IsBlank(text_[p])) ++p;
    return p >= text_.size() || IsLineEnd(text_[p]);
  }

  Status Error(int64_t column, const std::string& what) const {
    return Status::InvalidInput(source_ + ":" + std::to_string(line_) + ":" +
                                std::to_string(column) + ": " + what);
  }

  // Reads the next field of the current line into `field`. Sets `*last` when
  // the field is the line's last; the position then stays on that line.
  Status NextField(Field* field, bool* last) {
    while (pos_ < text_.size() && IsBlank(text_[pos_])) ++pos_;
    field->column = static_cast<int64_t>(pos_ - line_begin_) + 1;
    if (pos_ < text_.size() && text_[pos_] == '"') {
      Status status = ReadQuoted(field);
      if (!status.ok()) return status;
    } else {
      const size_t begin = pos_;
      while (pos_ < text_.size() && text_[pos_] != ',' && !IsLineEnd(text_[pos_])) {
        if (IsControl(static_cast<unsigned char>(text_[pos_]))) {
          return ControlByteError(pos_);
        }
        if (text_[pos_] == '"') {
          return Error(Column(pos_), "stray quote inside an unquoted cell");
        }
        ++pos_;
      }
      size_t end = pos_;
      while (end > begin && IsBlank(text_[end - 1])) --end;
      field->text = std::string_view(text_.data() + begin, end - begin);
    }
    return EndField(last);
  }

  // Rough number of lines, for reserving memory.
  size_t CountLines() const {
    return static_cast<size_t>(std::count(text_.begin(), text_.end(), '\n')) + 1;
  }

 private:
  int64_t Column(size_t pos) const { return static_cast<int64_t>(pos - line_begin_) + 1; }

  Status ControlByteError(size_t pos) const {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "binary data: byte 0x%02x is not text",
                  static_cast<unsigned char>(text_[pos]));
    return Error(Column(pos), buffer);
  }

  Status ReadQuoted(Field* field) {
    const size_t open = pos_++;
    field->unquoted.clear();
    while (true) {
      if (pos_ >= text_.size()) return Error(Column(open), "unterminated quoted cell");
      const char c = text_[pos_];
      if (IsLineEnd(c)) return Error(Column(open), "line break inside a quoted cell");
      if (IsControl(static_cast<unsigned char>(c))) return ControlByteError(pos_);
      ++pos_;
      if (c == '"') {
        if (pos_ < text_.size() && text_[pos_] == '"') {
          field->unquoted += '"';
          ++pos_;
          continue;
        }
        break;
      }
      field->unquoted += c;
    }
    while (pos_ < text_.size() && IsBlank(text_[pos_])) ++pos_;
    if (pos_ < text_.size() && text_[pos_] != ',' && !IsLineEnd(text_[pos_])) {
      return Error(Column(pos_), "text after a closing quote");
    }
    field->text = field->unquoted;
    return Status::Ok();
  }

  Status EndField(bool* last) {
    if (pos_ < text_.size() && text_[pos_] == ',') {
      ++pos_;
      *last = false;
      return Status::Ok();
    }
    *last = true;  // the caller ends the line with NextLine()
    return Status::Ok();
  }

 public:
  // Moves to the start of the next line.
  void NextLine() {
    while (pos_ < text_.size() && !IsLineEnd(text_[pos_])) ++pos_;
    EndLine();
  }

 private:
  void EndLine() {
    if (pos_ < text_.size() && text_[pos_] == '\r') {
      ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
    } else if (pos_ < text_.size() && text_[pos_] == '\n') {
      ++pos_;
    }
    ++line_;
    line_begin_ = pos_;
  }

  const std::string& text_;
  const std::string& source_;
  size_t pos_ = 0;
  size_t line_begin_ = 0;
  int64_t line_ = 1;
};

// Parses one numeric cell; `what` names the column for messages.
Status ParseNumber(const CsvScanner& scanner, const Field& field, const std::string& name,
                   double* value) {
  const char* begin = field.text.data();
  const char* end = begin + field.text.size();
  const std::string where = "column '" + name + "': ";
  if (begin == end) return scanner.Error(field.column, where + "empty cell");
  switch (ParsePlainNumber(begin, end, value)) {
    case NumberError::kNone:
      return Status::Ok();
    case NumberError::kOutOfRange:
      return scanner.Error(field.column,
                           where + "number out of the range of a double: " + Quote(field.text));
    case NumberError::kNotPlain:
      break;
  }
  return scanner.Error(field.column, where + "not a plain decimal number: " + Quote(field.text));
}

Status ReadHeader(CsvScanner* scanner, std::vector<std::string>* names) {
  bool last = false;
  bool all_numeric = true;
  std::unordered_set<std::string> seen;
  while (!last) {
    Field field;
    Status status = scanner->NextField(&field, &last);
    if (!status.ok()) return status;
    const std::string name(field.text);
    if (name.empty()) return scanner->Error(field.column, "empty column name in the header");
    if (!seen.insert(name).second) {
      return scanner->Error(field.column, "duplicated column name '" + name + "'");
    }
    double ignored = 0.0;
    all_numeric = all_numeric &&
                  ParsePlainNumber(name.data(), name.data() + name.size(), &ignored) != NumberError::kNotPlain;
    names->push_back(name);
  }
  if (all_numeric) {
    return scanner->Error(1, "no header line: the first line holds numbers, not column names");
  }
  scanner->NextLine();
  return Status::Ok();
}

// Reads one data row; on a non-numeric first cell, recognises a repeated
// header so that the message says so.
Status ReadRow(CsvScanner* scanner, const std::vector<std::string>& names,
               std::vector<std::vector<double>>* columns) {
  const size_t n = names.size();
  bool last = false;
  Field field;
  for (size_t j = 0; j < n; ++j) {
    if (last) {  // the missing cell would start where the line ends
      return scanner->Error(scanner->column(), "expected " + std::to_string(n) +
                                                   " cells, found " + std::to_string(j) +
                                                   " (ragged or truncated row)");
    }
    Status status = scanner->NextField(&field, &last);
    if (!status.ok()) return status;
    double value = 0.0;
    status = ParseNumber(*scanner, field, names[j], &value);
    if (!status.ok()) {
      // Only a non-number can be a repeated header: a column may be named "1".
      if (j == 0 && field.text == names[0]) {
        return scanner->Error(1, "header repeated in the middle of the data");
      }
      return status;
    }
    (*columns)[j].push_back(value);
  }
  if (!last) {  // the position is at the first cell too many
    return scanner->Error(scanner->column(), "expected " + std::to_string(n) +
                                                 " cells, found more (ragged row)");
  }
  scanner->NextLine();
  return Status::Ok();
}

}  // namespace

Status ParseCsv(const std::string& text, const std::string& source, Dataset* dataset) {
  CsvScanner scanner(text, source);
  if (scanner.RestIsBlank()) return Status::InvalidInput(source + ":1:1: file is empty");
  std::vector<std::string> names;
  Status status = ReadHeader(&scanner, &names);
  if (!status.ok()) return status;

  std::vector<std::vector<double>> columns(names.size());
  const size_t expected_rows = scanner.CountLines();
  for (auto& column : columns) column.reserve(expected_rows);
  while (!scanner.AtEnd()) {
    if (scanner.LineIsBlank()) {
      if (scanner.RestIsBlank()) break;
      return scanner.Error(1, "blank line between data rows");
    }
    status = ReadRow(&scanner, names, &columns);
    if (!status.ok()) return status;
  }
  if (columns[0].empty()) {
    return Status::InvalidInput(source + ":2:1: no data rows after the header");
  }
  *dataset = Dataset(source, 2);
  for (size_t j = 0; j < names.size(); ++j) {
    dataset->AddColumn(names[j], std::move(columns[j]));
  }
  return Status::Ok();
}

Status ReadCsv(const std::string& path, Dataset* dataset) {
  std::string text;
  Status status = ReadFileToString(path, &text);
  if (!status.ok()) return status;
  return ParseCsv(text, path, dataset);
}

std::string FormatCsv(const Dataset& dataset) {
  std::string out;
  const int n = dataset.num_columns();
  for (int j = 0; j < n; ++j) {
    if (j > 0) out += ',';
    out += dataset.column_names()[j];
  }
  out += '\n';
  out.reserve(out.size() + static_cast<size_t>(dataset.num_rows()) * static_cast<size_t>(n) * 12);
  for (int64_t r = 0; r < dataset.num_rows(); ++r) {
    for (int j = 0; j < n; ++j) {
      if (j > 0) out += ',';
      AppendShortest(dataset.column(j)[static_cast<size_t>(r)], &out);
    }
    out += '\n';
  }
  return out;
}

}  // namespace tirefit
