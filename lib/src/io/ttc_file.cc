#include "tirefit/io/ttc_file.h"

#include <algorithm>

#include "io/csv_scanner.h"
#include "io/file_text.h"
#include "io/table_readers.h"
#include "util/numbers.h"

namespace tirefit {
namespace {

// The end of the line that starts at `begin`.
size_t LineEnd(std::string_view text, size_t begin) {
  size_t end = begin;
  while (end < text.size() && !IsLineEnd(text[end])) ++end;
  return end;
}

bool AllNumbers(const LineCells& cells) {
  return std::all_of(cells.texts.begin(), cells.texts.end(), [](const std::string& cell) {
    double ignored = 0.0;
    return ParsePlainNumber(cell.data(), cell.data() + cell.size(), &ignored) !=
           NumberError::kNotPlain;
  });
}

// Reads the header line at `begin` (line 2: channels, 3: units) into
// `cells`, split at tabs when `tabs` (empty cells after the last one, from
// trailing tabs, dropped), else at runs of blanks; `*next` is where the
// next line starts.
Status ReadHeaderLine(std::string_view text, const std::string& source, size_t begin,
                      int64_t line, bool tabs, LineCells* cells, size_t* next) {
  CsvScanner scanner(text, source, begin, text.size(), line, tabs ? '\t' : kBlankRuns);
  Status status = ReadLineCells(&scanner, cells);
  while (tabs && cells->texts.size() > 1 && cells->texts.back().empty()) {
    cells->texts.pop_back();
    cells->columns.pop_back();
  }
  *next = scanner.position();
  return status;
}

}  // namespace

const std::map<std::string, std::string>& TtcVariableColumns() {
  static const std::map<std::string, std::string> columns = {
      {"alpha", "SA"}, {"kappa", "SR"}, {"gamma", "IA"}, {"fz", "FZ"}, {"p", "P"},
      {"vx", "V"},     {"fx", "FX"},    {"fy", "FY"},    {"mz", "MZ"}};
  return columns;
}

bool LooksLikeTtc(std::string_view text) {
  const size_t second = text.find('\n');
  if (second == std::string::npos) return false;
  const std::string_view line = text.substr(second + 1, LineEnd(text, second + 1) - second - 1);
  std::string cell;
  bool et = false, fz = false;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i < line.size() && !IsBlank(line[i])) {
      cell += line[i];
      continue;
    }
    et = et || cell == "ET";
    fz = fz || cell == "FZ";
    cell.clear();
  }
  return et && fz;
}

Status ParseTtcTable(std::string_view text, const std::string& source, const TableReading& reading,
                     Dataset* dataset) {
  const size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 BOM
  CsvScanner title(text, source, start, text.size(), 1);
  if (title.RestIsBlank()) return LocatedError(source, 1, 1, "file is empty");
  title.NextLine();
  if (title.AtEnd()) {
    return LocatedError(source, 2, 1, "no channel line: a TTC file has a title line, a line of "
                                      "channel names and a units line before its rows");
  }
  const size_t channels_begin = title.position();
  const bool tabs = text.find('\t', channels_begin) < LineEnd(text, channels_begin);
  LineCells names;
  size_t units_begin = 0;
  Status status = ReadHeaderLine(text, source, channels_begin, 2, tabs, &names, &units_begin);
  if (status.ok()) status = CheckColumnNames(source, 2, names);
  if (!status.ok()) return status;
  if (AllNumbers(names)) {
    return LocatedError(source, 2, 1, "line 2 holds numbers, not channel names (a TTC file has "
                                      "a title line, channel names and a units line before its rows)");
  }
  CsvScanner units_line(text, source, units_begin, text.size(), 3);
  if (units_line.LineIsBlank()) {
    return LocatedError(source, 3, 1, "no units line after the channel names");
  }
  LineCells units;
  TableLayout layout;
  status = ReadHeaderLine(text, source, units_begin, 3, tabs, &units, &layout.begin);
  if (!status.ok()) return status;
  if (AllNumbers(units)) {
    return LocatedError(source, 3, 1, "no units line: line 3 holds numbers where a TTC file "
                                      "gives each channel's unit");
  }
  if (units.texts.size() != names.texts.size()) {
    const size_t shorter = std::min(units.texts.size(), names.texts.size());
    return LocatedError(source, 3, units.columns[shorter == units.texts.size() ? shorter - 1 : shorter],
                        std::to_string(units.texts.size()) + " units for " +
                            std::to_string(names.texts.size()) + " channels");
  }
  layout.first_line = 4;
  layout.delimiter = kBlankRuns;
  layout.names = names.texts;
  layout.before_data = "the units line";
  layout.keep = KeepMask(layout.names, reading.columns);
  layout.file = reading.file;
  std::vector<std::vector<double>> columns;
  status = ReadTableRows(text, source, layout, &columns);
  if (!status.ok()) return status;
  Dataset result(source, layout.first_line);
  if (!layout.keep.empty()) result.set_file_column_names(layout.names);
  for (size_t j = 0; j < names.texts.size(); ++j) {
    if (!layout.keep.empty() && !layout.keep[j]) continue;
    result.AddColumn(names.texts[j], std::move(columns[static_cast<size_t>(result.num_columns())]));
    result.SetUnit(result.num_columns() - 1, units.texts[j],
                   source + ":3:" + std::to_string(units.columns[j]));
  }
  result.set_axes(Axes::kSae);
  result.set_format("TTC");
  result.set_variable_columns(TtcVariableColumns());
  *dataset = std::move(result);
  return Status::Ok();
}

Status ParseTtc(const std::string& text, const std::string& source, Dataset* dataset) {
  return ParseTtcTable(text, source, {}, dataset);
}

Status ReadTtc(const std::string& path, Dataset* dataset) {
  FileText file;
  Status status = file.Open(path);
  if (!status.ok()) return status;
  TableReading reading;
  reading.file = &file;
  return ParseTtcTable(file.text(), path, reading, dataset);
}

}  // namespace tirefit
