#include "io/csv_scanner.h"

#include <algorithm>
#include <cstring>
#include <unordered_set>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "util/huge_pages.h"
#include "util/parallel.h"

namespace tirefit {
namespace {

Status BlankLineError(const std::string& source, int64_t line) {
  return LocatedError(source, line, 1, "blank line between data rows");
}

// Parses one numeric cell; `name` names the column for messages.
Status ParseNumber(const CsvScanner& scanner, const Field& field, const std::string& name,
                   double* value) {
  const char* begin = field.text.data();
  const char* end = begin + field.text.size();
  if (begin == end) return scanner.Error(field.column, "column '" + name + "': empty cell");
  switch (ParsePlainNumber(begin, end, value)) {
    case NumberError::kNone:
      return Status::Ok();
    case NumberError::kOutOfRange:
      return scanner.Error(field.column, "column '" + name +
                                             "': number out of the range of a double: " +
                                             QuoteForMessage(field.text));
    case NumberError::kNotPlain:
      break;
  }
  return scanner.Error(field.column, "column '" + name + "': not a plain decimal number: " +
                                         QuoteForMessage(field.text));
}

// The message for a non-number in the first cell of a row: a repeated
// header or a comment after the data started, when it is one.
Status FirstCellError(const CsvScanner& scanner, const Field& field, const std::string& first_name,
                      Status status) {
  // Only a non-number can be a repeated header: a column may be named "1".
  if (field.text == first_name) return scanner.Error(1, "header repeated in the middle of the data");
  if (!field.text.empty() && field.text[0] == '#') {
    return scanner.Error(field.column, "comment line after the first data row ('#' lines may "
                                       "only come before the data)");
  }
  return status;
}

// Reads one data row: the value of name j goes to *out[j], or is only
// checked when out[j] is null (a column not kept).
Status ReadRow(CsvScanner* scanner, const std::vector<std::string>& names,
               const std::vector<double*>& out) {
  const size_t n = names.size();
  bool last = false;
  Field field;
  for (size_t j = 0; j < n; ++j) {
    if (last) {  // the missing cell would start where the line ends
      return scanner->Error(scanner->column(), "expected " + std::to_string(n) +
                                                   " cells, found " + std::to_string(j) +
                                                   " (ragged or truncated row)");
    }
    double value = 0.0;
    if (out[j] == nullptr ? scanner->TrySkipNumberCell(&last)
                          : scanner->TryNumberCell(&value, &last)) {
      if (out[j] != nullptr) *out[j] = value;
      continue;
    }
    Status status = scanner->NextField(&field, &last);
    if (!status.ok()) return status;
    status = ParseNumber(*scanner, field, names[j], &value);
    if (!status.ok()) return j == 0 ? FirstCellError(*scanner, field, names[0], status) : status;
    if (out[j] != nullptr) *out[j] = value;
  }
  if (!last) {  // the position is at the first cell too many
    return scanner->Error(scanner->column(), "expected " + std::to_string(n) +
                                                 " cells, found more (ragged row)");
  }
  scanner->NextLine();
  return Status::Ok();
}

// What one slice of the data lines held.
struct Slice {
  Status status;
  int64_t rows = 0;
  bool has_content = false;     // a line that is not blank
  int64_t trailing_blank = -1;  // first line of the blank lines that end it
};

// Text read before it is handed to TableLayout::release, in bytes.
constexpr size_t kReleaseBytes = size_t{8} << 20;

// Hands text[*released, pos) to `release` once it is kReleaseBytes long
// (or `final`), and moves *released to pos.
void ReleaseRead(const TableLayout& layout, size_t pos, bool final, size_t* released) {
  if (!layout.release || pos <= *released || (!final && pos - *released < kReleaseBytes)) return;
  layout.release(*released, pos);
  *released = pos;
}

// Reads the data rows of text[begin, end), whose first line is `line`, into
// `columns` (one per name, null for a column not kept; the row of line L at
// index L - layout.first_line).
Slice ReadSlice(std::string_view text, const std::string& source, size_t begin, size_t end,
                int64_t line, const TableLayout& layout, const std::vector<double*>& columns) {
  Slice slice;
  std::vector<double*> out(columns.size(), nullptr);
  CsvScanner scanner(text, source, begin, end, line, layout.delimiter);
  size_t released = begin;
  while (!scanner.AtEnd()) {
    ReleaseRead(layout, scanner.position(), false, &released);
    if (scanner.LineIsBlank()) {
      if (slice.trailing_blank < 0) slice.trailing_blank = scanner.line();
      scanner.NextLine();
      continue;
    }
    if (slice.trailing_blank >= 0) {
      slice.status = BlankLineError(source, slice.trailing_blank);
      return slice;
    }
    slice.has_content = true;
    const size_t row = static_cast<size_t>(scanner.line() - layout.first_line);
    for (size_t j = 0; j < columns.size(); ++j) {
      out[j] = columns[j] == nullptr ? nullptr : columns[j] + row;
    }
    slice.status = ReadRow(&scanner, layout.names, out);
    if (!slice.status.ok()) return slice;
    ++slice.rows;
  }
  ReleaseRead(layout, end, true, &released);
  return slice;
}

// Line ends in text[begin, end): LF, CRLF and a lone CR each count once.
int64_t CountLineEnds(std::string_view text, size_t begin, size_t end) {
  const char* data = text.data();
  int64_t count = 0;
  size_t i = begin;
#ifdef __SSE2__
  // 16 bytes at a time: each lane of `lanes` counts the line feeds of its
  // byte position for up to 255 steps, then the lanes are summed (psadbw).
  const __m128i feed = _mm_set1_epi8('\n');
  while (i + 16 <= end) {
    __m128i lanes = _mm_setzero_si128();
    for (int step = 0; step < 255 && i + 16 <= end; ++step, i += 16) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i));
      lanes = _mm_sub_epi8(lanes, _mm_cmpeq_epi8(bytes, feed));  // a match is -1
    }
    const __m128i sums = _mm_sad_epu8(lanes, _mm_setzero_si128());
    count += _mm_cvtsi128_si64(sums) + _mm_cvtsi128_si64(_mm_unpackhi_epi64(sums, sums));
  }
#endif
  for (; i < end; ++i) count += data[i] == '\n';
  if (std::memchr(data + begin, '\r', end - begin) == nullptr) return count;
  for (size_t i = begin; i < end; ++i) {
    count += text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n');
  }
  return count;
}

// CountLineEnds over text[begin, end) in pieces, each handed to
// layout.release once counted.
int64_t CountAndRelease(std::string_view text, const TableLayout& layout, size_t begin,
                        size_t end) {
  int64_t count = 0;
  for (size_t piece = begin; piece < end; piece += kReleaseBytes) {
    const size_t piece_end = std::min(end, piece + kReleaseBytes);
    count += CountLineEnds(text, piece, piece_end);
    if (layout.release) layout.release(piece, piece_end);
  }
  return count;
}

// Below this many bytes of data a single thread reads faster than two.
constexpr size_t kMinBytesPerSlice = 1 << 20;

}  // namespace

std::string QuoteForMessage(std::string_view text) {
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

Status LocatedError(const std::string& source, int64_t line, int64_t column,
                    const std::string& what) {
  return Status::InvalidInput(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                              ": " + what);
}

Status ReadLineCells(CsvScanner* scanner, LineCells* cells) {
  bool last = false;
  while (!last) {
    Field field;
    Status status = scanner->NextField(&field, &last);
    if (!status.ok()) return status;
    cells->texts.emplace_back(field.text);
    cells->columns.push_back(field.column);
  }
  scanner->NextLine();
  return Status::Ok();
}

Status CheckColumnNames(const std::string& source, int64_t line, const LineCells& cells) {
  std::unordered_set<std::string> seen;
  for (size_t j = 0; j < cells.texts.size(); ++j) {
    const std::string& name = cells.texts[j];
    if (name.empty()) return LocatedError(source, line, cells.columns[j], "empty column name");
    if (!seen.insert(name).second) {
      return LocatedError(source, line, cells.columns[j], "duplicated column name '" + name + "'");
    }
  }
  return Status::Ok();
}

std::vector<bool> KeepMask(const std::vector<std::string>& names,
                           const std::vector<std::string>& columns) {
  if (columns.empty()) return {};
  std::vector<bool> keep(names.size(), false);
  for (size_t j = 0; j < names.size(); ++j) {
    keep[j] = std::find(columns.begin(), columns.end(), names[j]) != columns.end();
  }
  return keep;
}

Status ReadTableRows(std::string_view text, const std::string& source, const TableLayout& layout,
                     std::vector<std::vector<double>>* columns) {
  const size_t n = layout.names.size();
  // The data lines are cut into slices at line feeds and read in parallel.
  const size_t data_begin = layout.begin;
  const size_t bytes = text.size() - data_begin;
  const int threads = static_cast<int>(
      std::max<size_t>(1, std::min<size_t>(ResolveThreadCount(0), bytes / kMinBytesPerSlice)));
  std::vector<size_t> cuts = {data_begin};
  for (int t = 1; t < threads; ++t) {
    const size_t newline = text.find('\n', data_begin + bytes * static_cast<size_t>(t) / threads);
    cuts.push_back(newline == std::string::npos ? text.size() : std::max(cuts.back(), newline + 1));
  }
  cuts.push_back(text.size());
  // Each slice's line ends, counted in parallel, give its first line and
  // the rows the columns can need (every line; blank ones only at the end).
  std::vector<int64_t> line_ends(static_cast<size_t>(threads));
  ParallelFor(threads, threads, [&](int t, int64_t, int64_t) {
    line_ends[static_cast<size_t>(t)] = CountAndRelease(text, layout, cuts[t], cuts[t + 1]);
  });
  std::vector<int64_t> first_lines = {layout.first_line};
  for (int t = 1; t <= threads; ++t) first_lines.push_back(first_lines.back() + line_ends[t - 1]);
  const size_t capacity = static_cast<size_t>(first_lines.back() - layout.first_line) + 1;
  std::vector<std::vector<double>> kept;
  std::vector<double*> targets(n, nullptr);
  for (size_t j = 0; j < n; ++j) {
    if (!layout.keep.empty() && !layout.keep[j]) continue;
    kept.push_back(ZeroColumn(capacity));
    targets[j] = kept.back().data();
  }
  std::vector<Slice> slices(static_cast<size_t>(threads));
  ParallelFor(threads, threads, [&](int t, int64_t, int64_t) {
    slices[static_cast<size_t>(t)] =
        ReadSlice(text, source, cuts[t], cuts[t + 1], first_lines[t], layout, targets);
  });
  int64_t pending_blank = -1;
  int64_t rows = 0;
  for (const Slice& slice : slices) {
    if (pending_blank >= 0 && slice.has_content) return BlankLineError(source, pending_blank);
    if (!slice.status.ok()) return slice.status;
    if (slice.has_content || pending_blank < 0) pending_blank = slice.trailing_blank;
    rows += slice.rows;
  }
  if (rows == 0) {
    return LocatedError(source, layout.first_line, 1, "no data rows after " + layout.before_data);
  }
  // Rows fill the columns from the top: only blank lines at the end of the
  // file are left over.
  for (std::vector<double>& column : kept) column.resize(static_cast<size_t>(rows));
  *columns = std::move(kept);
  return Status::Ok();
}

}  // namespace tirefit
