#include "tirefit/io/csv.h"

#include "io/csv_scanner.h"
#include "io/file_text.h"
#include "io/table_readers.h"
#include "util/numbers.h"

namespace tirefit {
namespace {

// The most frequent of ',' ';' and tab outside quotes in the line that
// starts at `begin` (',' when it holds none, and on ties in that order).
char DetectDelimiter(std::string_view text, size_t begin) {
  const char candidates[] = {',', ';', '\t'};
  int64_t counts[3] = {0, 0, 0};
  bool quoted = false;
  for (size_t i = begin; i < text.size() && !IsLineEnd(text[i]); ++i) {
    if (text[i] == '"') quoted = !quoted;
    for (int k = 0; k < 3 && !quoted; ++k) counts[k] += text[i] == candidates[k];
  }
  int best = 0;
  for (int k = 1; k < 3; ++k) best = counts[k] > counts[best] ? k : best;
  return candidates[best];
}

// Moves `scanner` past comment lines.
void SkipComments(CsvScanner* scanner) {
  while (!scanner->AtEnd() && scanner->LineIsComment()) scanner->NextLine();
}

Status ReadHeader(CsvScanner* scanner, std::vector<std::string>* names) {
  const int64_t line = scanner->line();
  LineCells cells;
  Status status = ReadLineCells(scanner, &cells);
  if (status.ok()) status = CheckColumnNames(scanner->source(), line, cells);
  if (!status.ok()) return status;
  bool all_numeric = true;
  for (const std::string& name : cells.texts) {
    double ignored = 0.0;
    all_numeric = all_numeric && ParsePlainNumber(name.data(), name.data() + name.size(),
                                                  &ignored) != NumberError::kNotPlain;
  }
  if (all_numeric) {
    return LocatedError(scanner->source(), line, 1,
                        "no header line: the first line holds numbers, not column names");
  }
  *names = std::move(cells.texts);
  return Status::Ok();
}

}  // namespace

bool CsvOptions::IsValid(std::string* error) const {
  if (delimiter == 0 || delimiter == ',' || delimiter == ';' || delimiter == '\t') return true;
  *error = "delimiter: must be ',', ';', tab or 0 (detect)";
  return false;
}

bool ParseCsvDelimiter(const std::string& name, char* delimiter) {
  if (name.empty()) *delimiter = 0;
  else if (name == "," || name == ";") *delimiter = name[0];
  else if (name == "tab") *delimiter = '\t';
  else return false;
  return true;
}

Status ParseCsvTable(std::string_view text, const std::string& source, const CsvOptions& options,
                     const TableReading& reading, Dataset* dataset) {
  std::string error;
  if (!options.IsValid(&error)) return Status::InvalidInput(source + ": " + error);
  const size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 BOM
  CsvScanner probe(text, source, start, text.size(), 1);
  SkipComments(&probe);
  if (probe.RestIsBlank()) return LocatedError(source, 1, 1, "file is empty");
  TableLayout layout;
  layout.delimiter =
      options.delimiter != 0 ? options.delimiter : DetectDelimiter(text, probe.position());
  CsvScanner header(text, source, probe.position(), text.size(), probe.line(), layout.delimiter);
  Status status = ReadHeader(&header, &layout.names);
  if (!status.ok()) return status;
  SkipComments(&header);
  layout.begin = header.position();
  layout.first_line = header.line();
  layout.keep = KeepMask(layout.names, reading.columns);
  layout.file = reading.file;
  std::vector<std::vector<double>> columns;
  status = ReadTableRows(text, source, layout, &columns);
  if (!status.ok()) return status;
  *dataset = Dataset(source, layout.first_line);
  if (!layout.keep.empty()) dataset->set_file_column_names(layout.names);
  size_t k = 0;
  for (size_t j = 0; j < layout.names.size(); ++j) {
    if (layout.keep.empty() || layout.keep[j]) dataset->AddColumn(layout.names[j], std::move(columns[k++]));
  }
  return Status::Ok();
}

Status ParseCsv(const std::string& text, const std::string& source, Dataset* dataset,
                const CsvOptions& options) {
  return ParseCsvTable(text, source, options, {}, dataset);
}

Status ReadCsv(const std::string& path, Dataset* dataset, const CsvOptions& options) {
  FileText file;
  Status status = file.Open(path);
  if (!status.ok()) return status;
  TableReading reading;
  reading.file = &file;
  return ParseCsvTable(file.text(), path, options, reading, dataset);
}

std::string CsvCell(const std::string& text) {
  // A ';' or a tab could make the reader detect another delimiter, a
  // leading '#' a comment line.
  const bool quote = text.find_first_of(",;\t\"\n\r") != std::string::npos || text.empty() ||
                     text.front() == '#' || IsBlank(text.front()) || IsBlank(text.back()) ||
                     text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  if (!quote) return text;
  std::string cell = "\"";
  for (char c : text) {
    if (c == '"') cell += '"';
    cell += c;
  }
  return cell + '"';
}

std::string FormatCsv(const Dataset& dataset) {
  std::string out;
  const int n = dataset.num_columns();
  for (int j = 0; j < n; ++j) {
    if (j > 0) out += ',';
    out += CsvCell(dataset.column_names()[j]);  // as ParseCsv reads it back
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
