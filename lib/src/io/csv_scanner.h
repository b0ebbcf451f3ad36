#ifndef TIREFIT_SRC_IO_CSV_SCANNER_H_
#define TIREFIT_SRC_IO_CSV_SCANNER_H_

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "io/file_text.h"
#include "tirefit/status.h"
#include "util/numbers.h"

namespace tirefit {

/// The separator of a scanner that splits cells at runs of spaces and tabs
/// (TTC rows) rather than at one delimiter byte.
constexpr char kBlankRuns = ' ';

inline bool IsBlank(char c) { return c == ' ' || c == '\t'; }
inline bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }
/// Bytes that never belong in a text table: C0 controls other than tab and
/// the line ends, and DEL.
inline bool IsControl(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f;
}

/// `text` (its first 40 bytes, control bytes as \xNN) in single quotes, for
/// messages.
std::string QuoteForMessage(std::string_view text);

/// "source:line:column: what", the form of every refusal of a table reader.
Status LocatedError(const std::string& source, int64_t line, int64_t column,
                    const std::string& what);

/// One cell of a line: its text (unquoted) and where it started.
struct Field {
  std::string_view text;
  int64_t column = 0;    ///< 1-based byte column of the cell's first character
  std::string unquoted;  ///< storage when the cell was quoted
};

/// Scans a delimited text line by line, tracking positions so that every
/// error names "source:line:column". The delimiter is ',', ';' or '\t'
/// (blanks around a cell are dropped: spaces and tabs, or only spaces when
/// tab is the delimiter), or kBlankRuns: cells are separated by runs of
/// spaces and tabs, and blanks at either end of a line are dropped. A
/// double-quoted cell may hold the delimiter ("" is a quote inside quotes).
class CsvScanner {
 public:
  /// Scans text[begin, end), whose first line is line `line` of the file.
  CsvScanner(std::string_view text, const std::string& source, size_t begin, size_t end,
             int64_t line, char delimiter = ',')
      : text_(text), source_(source), end_(end), pos_(begin), line_begin_(begin), line_(line),
        delimiter_(delimiter) {}

  const std::string& source() const { return source_; }
  int64_t line() const { return line_; }
  /// 1-based column of the current position.
  int64_t column() const { return Column(pos_); }
  size_t position() const { return pos_; }
  bool AtEnd() const { return pos_ >= end_; }
  /// True when the rest of the text is only line ends and blanks.
  bool RestIsBlank() const {
    return std::all_of(text_.begin() + static_cast<std::ptrdiff_t>(pos_),
                       text_.begin() + static_cast<std::ptrdiff_t>(end_),
                       [](char c) { return IsBlank(c) || IsLineEnd(c); });
  }
  /// True when the current line holds nothing but blanks.
  bool LineIsBlank() const { return AtLineEnd(SkipBlanks(pos_)); }
  /// True when the current line's first non-blank byte is '#'.
  bool LineIsComment() const {
    const size_t p = SkipBlanks(pos_);
    return p < end_ && text_[p] == '#';
  }

  Status Error(int64_t column, const std::string& what) const {
    return LocatedError(source_, line_, column, what);
  }

  /// Reads the next field of the current line into `field`. Sets `*last`
  /// when the field is the line's last; the position then stays on that
  /// line.
  Status NextField(Field* field, bool* last) {
    pos_ = SkipPad(pos_);
    field->column = Column(pos_);
    if (pos_ < end_ && text_[pos_] == '"') {
      Status status = ReadQuoted(field);
      if (!status.ok()) return status;
    } else {
      const size_t begin = pos_;
      while (pos_ < end_ && !IsSeparator(text_[pos_]) && !IsLineEnd(text_[pos_])) {
        if (IsControl(static_cast<unsigned char>(text_[pos_]))) return ControlByteError(pos_);
        if (text_[pos_] == '"') return Error(Column(pos_), "stray quote inside an unquoted cell");
        ++pos_;
      }
      size_t end = pos_;
      while (end > begin && IsPad(text_[end - 1])) --end;
      field->text = std::string_view(text_.data() + begin, end - begin);
    }
    EndField(last);
    return Status::Ok();
  }

  /// The common data cell: an unquoted plain number, perhaps with blanks
  /// around it, ending at a separator or the line end, read in one pass.
  /// Returns false without moving for anything else; the caller then takes
  /// NextField, which names what is wrong.
  bool TryNumberCell(double* value, bool* last) {
    const size_t p = SkipPad(pos_);
    const char* stop = ReadPlainNumberPrefix(text_.data() + p, text_.data() + end_, value);
    if (stop == nullptr) return false;
    const size_t q = static_cast<size_t>(stop - text_.data());
    if (!EndsCell(q)) return false;
    pos_ = q;
    EndField(last);
    return true;
  }

  /// TryNumberCell for a cell whose value is not kept: the same checks (a
  /// plain number that fits a double, ending the cell), without converting
  /// it unless it could overflow (an exponent, or more digits than a
  /// double's range has).
  bool TrySkipNumberCell(bool* last) {
    const size_t p = SkipPad(pos_);
    const char* stop = SkipPlainNumberPrefix(text_.data() + p, text_.data() + end_);
    if (stop == nullptr) return false;
    const size_t q = static_cast<size_t>(stop - text_.data());
    if (!EndsCell(q)) return false;
    pos_ = q;
    EndField(last);
    return true;
  }

  /// The common data row in one pass, for a single-byte delimiter: one
  /// cell per entry of `values`, each a plain number with nothing around it
  /// (no padding, no quotes) that TryNumberCell accepts (its value then goes
  /// to *values[j]) or, where values[j] is null, TrySkipNumberCell does;
  /// then the line's end. Moves to the next line and returns true; returns
  /// false without moving for anything else (the caller then reads the row
  /// cell by cell, which names what is wrong). Whatever it accepts, the cell
  /// by cell reading accepts with the same values.
  bool TryPlainRow(const std::vector<double*>& values) {
    const char* const text = text_.data();
    const char* const end = text + end_;
    const char* p = text + pos_;
    const size_t n = values.size();
    for (size_t j = 0;; ++j) {
      p = values[j] == nullptr ? SkipPlainNumberPrefix(p, end)
                               : ReadPlainNumberPrefix(p, end, values[j]);
      if (p == nullptr) return false;
      if (j + 1 == n) break;
      if (p == end || *p != delimiter_) return false;
      ++p;
    }
    if (p != end && !IsLineEnd(*p)) return false;
    pos_ = static_cast<size_t>(p - text);
    NextLine();
    return true;
  }

  /// Moves to the start of the next line.
  void NextLine() {
    while (pos_ < end_ && !IsLineEnd(text_[pos_])) ++pos_;
    if (pos_ < end_ && text_[pos_] == '\r') {
      ++pos_;
      if (pos_ < end_ && text_[pos_] == '\n') ++pos_;
    } else if (pos_ < end_ && text_[pos_] == '\n') {
      ++pos_;
    }
    ++line_;
    line_begin_ = pos_;
  }

 private:
  int64_t Column(size_t pos) const { return static_cast<int64_t>(pos - line_begin_) + 1; }
  // The end of the plain number at `begin` when it fits a double (as
  // ReadPlainNumberPrefix accepts it), without converting it unless it
  // could overflow; null for anything else.
  static const char* SkipPlainNumberPrefix(const char* begin, const char* end) {
    const char* stop = DecimalEnd(begin, end);
    if (stop != nullptr) return stop;
    // an exponent, no digits, or a long number
    stop = PlainNumberEnd(begin, end);
    if (stop == begin) return nullptr;
    double ignored = 0.0;
    if (MayOverflow(begin, stop) && ConvertPlainNumber(begin, stop, &ignored) != NumberError::kNone) {
      return nullptr;
    }
    return stop;
  }
  // The end of the common plain number at `begin`, [+-]digits[.digits]
  // with at least one digit, shorter than 300 bytes and not followed by an
  // exponent (so that it fits a double); null for anything else.
  static const char* DecimalEnd(const char* begin, const char* end) {
    const char* p = begin;
    if (p != end && (*p == '-' || *p == '+')) ++p;
    const char* integer = p;
    while (p != end && IsDecimalDigit(*p)) ++p;
    std::ptrdiff_t digits = p - integer;
    if (p != end && *p == '.') {
      const char* fraction = ++p;
      while (p != end && IsDecimalDigit(*p)) ++p;
      digits += p - fraction;
    }
    if (digits == 0 || p - begin >= 300 || (p != end && (*p == 'e' || *p == 'E'))) return nullptr;
    return p;
  }
  // Whether the plain number [begin, end) might lie beyond the largest
  // double (about 1.8e308): it has an exponent or 300 characters or more.
  static bool MayOverflow(const char* begin, const char* end) {
    if (end - begin >= 300) return true;
    for (const char* p = begin; p != end; ++p) {
      if (*p == 'e' || *p == 'E') return true;
    }
    return false;
  }
  bool BlankRuns() const { return delimiter_ == kBlankRuns; }
  bool IsSeparator(char c) const { return BlankRuns() ? IsBlank(c) : c == delimiter_; }
  // Blanks dropped around a cell: spaces, and tabs unless they delimit.
  bool IsPad(char c) const { return c == ' ' || (c == '\t' && delimiter_ != '\t'); }
  bool AtLineEnd(size_t p) const { return p >= end_ || IsLineEnd(text_[p]); }
  size_t SkipBlanks(size_t p) const {
    while (p < end_ && IsBlank(text_[p])) ++p;
    return p;
  }
  size_t SkipPad(size_t p) const {
    while (p < end_ && IsPad(text_[p])) ++p;
    return p;
  }
  // True when a cell whose text ends before `p` ends there: at a separator
  // or the line end, perhaps after padding.
  bool EndsCell(size_t p) const {
    if (BlankRuns()) return AtLineEnd(p) || IsBlank(text_[p]);
    p = SkipPad(p);
    return AtLineEnd(p) || text_[p] == delimiter_;
  }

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
      if (pos_ >= end_) return Error(Column(open), "unterminated quoted cell");
      const char c = text_[pos_];
      if (IsLineEnd(c)) return Error(Column(open), "line break inside a quoted cell");
      if (IsControl(static_cast<unsigned char>(c))) return ControlByteError(pos_);
      ++pos_;
      if (c == '"') {
        if (pos_ < end_ && text_[pos_] == '"') {
          field->unquoted += '"';
          ++pos_;
          continue;
        }
        break;
      }
      field->unquoted += c;
    }
    if (!EndsCell(pos_)) return Error(Column(SkipPad(pos_)), "text after a closing quote");
    field->text = field->unquoted;
    return Status::Ok();
  }

  // Moves past the separator after a cell; `*last` when the line ends
  // instead (the caller ends a line with NextLine()).
  void EndField(bool* last) {
    pos_ = BlankRuns() ? SkipBlanks(pos_) : SkipPad(pos_);
    *last = BlankRuns() ? AtLineEnd(pos_) : !(pos_ < end_ && text_[pos_] == delimiter_);
    if (!*last && !BlankRuns()) ++pos_;
  }

  std::string_view text_;
  const std::string& source_;
  size_t end_;
  size_t pos_;
  size_t line_begin_;
  int64_t line_;
  char delimiter_;
};

/// The cells of the scanner's current line, each as text with its column;
/// the scanner then stands at the next line.
struct LineCells {
  std::vector<std::string> texts;
  std::vector<int64_t> columns;
};
Status ReadLineCells(CsvScanner* scanner, LineCells* cells);

/// Column names from `cells` (a header line): refuses an empty or repeated
/// name; `line` names the line in messages.
Status CheckColumnNames(const std::string& source, int64_t line, const LineCells& cells);

/// Where the data rows of a table start and what they are read against.
struct TableLayout {
  size_t begin = 0;             ///< Byte offset of the first data line.
  int64_t first_line = 2;       ///< Its line number.
  char delimiter = ',';         ///< As CsvScanner's.
  std::vector<std::string> names;
  /// What comes before the data, for the message of a table without rows:
  /// "the header", "the units line".
  std::string before_data = "the header";
  /// Per name, whether its values are kept (empty: every column). The
  /// cells of a column not kept are checked as strictly, not stored.
  std::vector<bool> keep;
  /// The file the text is of, or null for text in memory. A mapped file's
  /// rows are read from the file in chunks (FileText::Copy), and any pages
  /// of the mapping read through are let go (FileText::Release).
  const FileText* file = nullptr;
};

/// The `keep` mask of `names` for the names in `columns` (a name not among
/// them is no error); empty when `columns` is.
std::vector<bool> KeepMask(const std::vector<std::string>& names,
                           const std::vector<std::string>& columns);

/// Reads every data row of `text` from `layout.begin` to the end into one
/// column per kept name (in order), in parallel slices cut at line feeds:
/// the first appends to the result's columns, the others to their own,
/// appended after (no pass counting lines first, no zero-filled columns);
/// the first error in file order wins, with the message one pass from the
/// top would give (a failed slice is read again from its first line, known
/// once the slices before it are read). Every row must hold
/// one plain number per name, kept or not; blank lines may only end the
/// file; a '#' line after the first row is refused as a misplaced comment.
Status ReadTableRows(std::string_view text, const std::string& source, const TableLayout& layout,
                     std::vector<std::vector<double>>* columns);

}  // namespace tirefit

#endif  // TIREFIT_SRC_IO_CSV_SCANNER_H_
