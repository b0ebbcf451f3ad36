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

// Reads one data row: the value of name j goes to the end of *out[j], or
// is only checked when out[j] is null (a column not kept).
Status ReadRow(CsvScanner* scanner, const std::vector<std::string>& names,
               const std::vector<std::vector<double>*>& out) {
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
      if (out[j] != nullptr) out[j]->push_back(value);
      continue;
    }
    Status status = scanner->NextField(&field, &last);
    if (!status.ok()) return status;
    status = ParseNumber(*scanner, field, names[j], &value);
    if (!status.ok()) return j == 0 ? FirstCellError(*scanner, field, names[0], status) : status;
    if (out[j] != nullptr) out[j]->push_back(value);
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
  int64_t lines = 0;            // lines read (all of them when status is ok)
  bool has_content = false;     // a line that is not blank
  int64_t trailing_blank = -1;  // first line of the blank lines that end it
};

// Text read through before its pages are let go, in bytes.
constexpr size_t kReleaseBytes = size_t{8} << 20;

// Lets the pages of text[*released, pos) go once it is kReleaseBytes long
// (or `final`), and moves *released to pos.
void ReleaseRead(const TableLayout& layout, size_t pos, bool final, size_t* released) {
  if (layout.file == nullptr || pos <= *released || (!final && pos - *released < kReleaseBytes)) {
    return;
  }
  layout.file->Release(*released, pos);
  *released = pos;
}

// Rows CsvScanner::TryPlainRow reads into RowSink's block before they are
// appended to the columns: the block stays in cache, and the columns are
// written a run of values at a time rather than one value of each at a time
// (the stores of a row's values to as many columns were a third of a read).
constexpr size_t kBlockRows = 512;

// Where a slice's rows go: `columns` (one per name, null for a column not
// kept), through a block of kBlockRows rows for the plain rows.
class RowSink {
 public:
  explicit RowSink(const std::vector<std::vector<double>*>& columns)
      : columns_(columns), targets_(columns.size(), nullptr) {
    for (size_t j = 0; j < columns.size(); ++j) {
      if (columns[j] != nullptr) kept_.push_back(j);
    }
    block_.resize(kept_.size() * kBlockRows);
    Reset();
  }
  const std::vector<std::vector<double>*>& columns() const { return columns_; }
  /// Per name, where TryPlainRow puts the next row's value (null: not kept).
  const std::vector<double*>& targets() const { return targets_; }
  /// Takes the row TryPlainRow just read into targets().
  void Commit() {
    for (size_t j : kept_) ++targets_[j];
    if (++rows_ == kBlockRows) Flush();
  }
  /// Appends the block's rows to the columns (before a row read cell by
  /// cell, and at the end).
  void Flush() {
    if (rows_ == 0) return;
    for (size_t k = 0; k < kept_.size(); ++k) {
      const double* first = block_.data() + k * kBlockRows;
      columns_[kept_[k]]->insert(columns_[kept_[k]]->end(), first, first + rows_);
    }
    Reset();
  }

 private:
  void Reset() {
    rows_ = 0;
    for (size_t k = 0; k < kept_.size(); ++k) targets_[kept_[k]] = block_.data() + k * kBlockRows;
  }

  const std::vector<std::vector<double>*>& columns_;
  std::vector<size_t> kept_;    // the names kept
  std::vector<double> block_;   // kBlockRows values of each kept name
  std::vector<double*> targets_;
  size_t rows_ = 0;             // in the block
};

// Reads the rows from the scanner's position to its end onto `sink`,
// counting them in `slice`; false at the first error (slice->status). When
// `released` is not null, the text read is let go as it goes.
bool ReadRows(CsvScanner* scanner, const TableLayout& layout, RowSink* sink, Slice* slice,
              size_t* released) {
  const bool try_plain = layout.delimiter != kBlankRuns;
  while (!scanner->AtEnd()) {
    if (released != nullptr) ReleaseRead(layout, scanner->position(), false, released);
    if (try_plain && slice->trailing_blank < 0 && scanner->TryPlainRow(sink->targets())) {
      sink->Commit();
      slice->has_content = true;
      ++slice->rows;
      continue;
    }
    if (scanner->LineIsBlank()) {
      if (slice->trailing_blank < 0) slice->trailing_blank = scanner->line();
      scanner->NextLine();
      continue;
    }
    if (slice->trailing_blank >= 0) {
      slice->status = BlankLineError(scanner->source(), slice->trailing_blank);
      return false;
    }
    slice->has_content = true;
    sink->Flush();  // the rows before this one first
    slice->status = ReadRow(scanner, layout.names, sink->columns());
    if (!slice->status.ok()) return false;
    ++slice->rows;
  }
  sink->Flush();
  return true;
}

// Reads the data rows of text[begin, end), whose first line is `line`, onto
// the ends of `columns` (one per name, null for a column not kept).
Slice ReadSlice(std::string_view text, const std::string& source, size_t begin, size_t end,
                int64_t line, const TableLayout& layout,
                const std::vector<std::vector<double>*>& columns) {
  Slice slice;
  RowSink sink(columns);
  CsvScanner scanner(text, source, begin, end, line, layout.delimiter);
  size_t released = begin;
  if (!ReadRows(&scanner, layout, &sink, &slice, &released)) return slice;
  slice.lines = scanner.line() - line;
  ReleaseRead(layout, end, true, &released);
  return slice;
}

// Bytes of the file a slice reads at a time (a longer line grows them).
constexpr size_t kChunkBytes = size_t{256} << 10;

// ReadSlice over the same bytes, read from `file` a chunk of whole lines
// at a time into a buffer that stays in cache, not from its mapping.
Slice ReadSliceFromFile(const FileText& file, const std::string& source, size_t begin, size_t end,
                        int64_t line, const TableLayout& layout,
                        const std::vector<std::vector<double>*>& columns) {
  Slice slice;
  RowSink sink(columns);
  std::string buffer(std::min(kChunkBytes, end - begin), '\0');
  size_t offset = begin;  // of buffer[0] in the file
  size_t filled = 0;
  int64_t next_line = line;
  while (offset + filled < end) {
    const size_t wanted = std::min(buffer.size() - filled, end - offset - filled);
    if (!file.Copy(offset + filled, wanted, &buffer[filled])) {
      slice.status = Status::IoError(source + ": cannot read: the file changed while it was read "
                                              "(shortened by another process?)");
      return slice;
    }
    filled += wanted;
    size_t lines_end = filled;  // after the buffer's last line feed, or the slice's end
    if (offset + filled < end) {
      const size_t feed = std::string_view(buffer.data(), filled).rfind('\n');
      if (feed == std::string_view::npos) {
        buffer.resize(2 * buffer.size());
        continue;
      }
      lines_end = feed + 1;
    }
    CsvScanner scanner(std::string_view(buffer.data(), lines_end), source, 0, lines_end, next_line,
                       layout.delimiter);
    if (!ReadRows(&scanner, layout, &sink, &slice, nullptr)) return slice;
    next_line = scanner.line();
    std::memmove(&buffer[0], &buffer[lines_end], filled - lines_end);  // the partial line
    offset += lines_end;
    filled -= lines_end;
  }
  slice.lines = next_line - line;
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

// The line ends of this many pieces of kSampleBytes, spread over a slice,
// give its estimated rows.
constexpr size_t kSamples = 4;
constexpr size_t kSampleBytes = size_t{16} << 10;

// The rows text[begin, end) is likely to hold, at the density of the piece
// of it sampled with the most line ends, with an eighth to spare: the
// capacity to reserve for its columns (more rows only cost a reallocation).
size_t EstimateRows(std::string_view text, size_t begin, size_t end) {
  const size_t bytes = end - begin;
  const size_t sample = std::min(bytes, kSampleBytes);
  if (sample == 0) return 0;
  int64_t most = 0;
  for (size_t k = 0; k < kSamples; ++k) {
    const size_t piece = begin + (bytes - sample) * k / (kSamples - 1);
    most = std::max(most, CountLineEnds(text, piece, piece + sample));
  }
  return static_cast<size_t>(static_cast<double>(bytes) / static_cast<double>(sample) *
                             static_cast<double>(most + 1) * 1.125) + 16;
}

// `count` empty columns with room for `rows` each.
std::vector<std::vector<double>> ReservedColumns(size_t count, size_t rows) {
  std::vector<std::vector<double>> columns;
  for (size_t k = 0; k < count; ++k) columns.push_back(ReservedColumn(rows));
  return columns;
}

// The entries of `columns` for the names `keep` marks (every name when
// `keep` is empty), in order; null for the others.
std::vector<std::vector<double>*> ColumnTargets(const std::vector<bool>& keep, size_t names,
                                                std::vector<std::vector<double>>* columns) {
  std::vector<std::vector<double>*> targets(names, nullptr);
  size_t k = 0;
  for (size_t j = 0; j < names; ++j) {
    if (keep.empty() || keep[j]) targets[j] = &(*columns)[k++];
  }
  return targets;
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
  // Slice 0 reads into the result, whose columns have room for every row;
  // the others into their own, appended once all are read. A slice's first
  // line, known only then, is taken as 0 meanwhile: a slice that failed is
  // read again from the text, from its true first line, for the message
  // (not one the file failed to give: its text may be gone).
  const bool from_file = layout.file != nullptr && layout.file->mapped();
  const size_t kept_count = layout.keep.empty()
                                ? n
                                : static_cast<size_t>(
                                      std::count(layout.keep.begin(), layout.keep.end(), true));
  std::vector<std::vector<std::vector<double>>> parts(static_cast<size_t>(threads));
  std::vector<Slice> slices(static_cast<size_t>(threads));
  ParallelFor(threads, threads, [&](int t, int64_t, int64_t) {
    const size_t s = static_cast<size_t>(t);
    parts[s] = ReservedColumns(
        kept_count, EstimateRows(text, cuts[s], t == 0 ? text.size() : cuts[s + 1]));
    const int64_t line = t == 0 ? layout.first_line : 0;
    const std::vector<std::vector<double>*> targets = ColumnTargets(layout.keep, n, &parts[s]);
    slices[s] = from_file ? ReadSliceFromFile(*layout.file, source, cuts[s], cuts[s + 1], line,
                                              layout, targets)
                          : ReadSlice(text, source, cuts[s], cuts[s + 1], line, layout, targets);
  });
  int64_t pending_blank = -1;
  int64_t rows = 0;
  int64_t line = layout.first_line;
  for (size_t s = 0; s < slices.size(); ++s) {
    Slice slice = std::move(slices[s]);
    if (!slice.status.ok() && slice.status.code() != StatusCode::kIoError) {
      std::vector<std::vector<double>> scratch(kept_count);
      slice = ReadSlice(text, source, cuts[s], cuts[s + 1], line, layout,
                        ColumnTargets(layout.keep, n, &scratch));
    } else if (s > 0 && slice.trailing_blank >= 0) {
      slice.trailing_blank += line;
    }
    if (pending_blank >= 0 && slice.has_content) return BlankLineError(source, pending_blank);
    if (!slice.status.ok()) return slice.status;
    if (slice.has_content || pending_blank < 0) pending_blank = slice.trailing_blank;
    rows += slice.rows;
    line += slice.lines;
  }
  if (rows == 0) {
    return LocatedError(source, layout.first_line, 1, "no data rows after " + layout.before_data);
  }
  std::vector<std::vector<double>>& kept = parts[0];
  // On this thread: appending the columns on two threads at once (their
  // page faults together) was slower on the 2-vCPU VM when it was loaded
  // (85-99 ms a read against 98-110, 3 rounds).
  for (size_t k = 0; k < kept_count; ++k) {
    for (size_t s = 1; s < parts.size(); ++s) {
      kept[k].insert(kept[k].end(), parts[s][k].begin(), parts[s][k].end());
    }
  }
  *columns = std::move(kept);
  return Status::Ok();
}

}  // namespace tirefit
