#include "tirefit/io/data_file.h"

#include <sys/stat.h>

#include <string_view>

#include "io/file_text.h"
#include "io/table_readers.h"
#include "tirefit/io/mat_file.h"
#include "tirefit/io/ttc_file.h"
#include "tirefit/io/units.h"
#include "util/enum_names.h"
#include "util/split.h"

namespace tirefit {
namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsTtc(std::string_view text, const std::string& source, DataFormat format) {
  if (format != DataFormat::kAuto) return format == DataFormat::kTtc;
  return EndsWith(source, ".dat") || EndsWith(source, ".DAT") || LooksLikeTtc(text);
}

// A MAT file by the format or the name; a file whose bytes look like one is
// found once it is read (ReadDataFile).
bool IsMatByName(const std::string& path, DataFormat format) {
  if (format != DataFormat::kAuto) return format == DataFormat::kMat;
  return EndsWith(path, ".mat") || EndsWith(path, ".MAT");
}

bool IsRegularFile(const std::string& path) {
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

// Sets the units "COLUMN:UNIT,..." names (--units) on `dataset`'s columns.
Status ApplyUnits(const std::string& spec, Dataset* dataset) {
  for (const std::string& item : SplitList(spec)) {
    const size_t colon = item.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == item.size()) {
      return Status::InvalidInput("--units: '" + item + "' is not COLUMN:UNIT");
    }
    const std::string column = item.substr(0, colon);
    const std::string unit = item.substr(colon + 1);
    const int index = dataset->FindColumn(column);
    if (index < 0) {
      return Status::InvalidInput("--units: no column '" + column + "' in " + dataset->source() +
                                  " (columns: " + dataset->ColumnList() + ")");
    }
    Unit found;
    if (!FindUnit(unit, &found)) {
      return Status::InvalidInput("--units: unknown unit '" + unit + "' for column '" + column +
                                  "' (docs/data.md lists the units)");
    }
    dataset->SetUnit(index, unit, "--units");
  }
  return Status::Ok();
}

// The columns to keep: options.columns and those --units names (so that
// --units on a column is checked against the file); empty: all.
std::vector<std::string> KeptColumns(const DataFileOptions& options) {
  if (options.columns.empty()) return {};
  std::vector<std::string> columns = options.columns;
  for (const std::string& item : SplitList(options.units)) columns.push_back(item.substr(0, item.rfind(':')));
  return columns;
}

// --units and --axes over what a reader read.
Status ApplyUnitsAndAxes(const DataFileOptions& options, Dataset* dataset) {
  const Status status = ApplyUnits(options.units, dataset);
  if (status.ok() && options.axes.has_value()) dataset->set_axes(*options.axes);
  return status;
}

// ReadDataFile for a MATLAB file, which matio opens by its path.
Status ReadMatDataFile(const std::string& path, const DataFileOptions& options, Dataset* dataset) {
  std::string error;
  if (!options.IsValid(&error)) return Status::InvalidInput(error);
  Dataset result;
  Status status = ReadMat(path, KeptColumns(options), &result);
  if (status.ok()) status = ApplyUnitsAndAxes(options, &result);
  if (!status.ok()) return status;
  *dataset = std::move(result);
  return Status::Ok();
}

// ParseDataFile over `text`, `file` as TableReading's.
Status ParseDataText(std::string_view text, const std::string& source,
                     const DataFileOptions& options, const FileText* file, Dataset* dataset) {
  std::string error;
  if (!options.IsValid(&error)) return Status::InvalidInput(error);
  if (options.format == DataFormat::kMat ||
      (options.format == DataFormat::kAuto && LooksLikeMat(text))) {
    return Status::InvalidInput(source + ": a MATLAB .mat file is read from its path (matio opens "
                                         "files by name), not from standard input or memory");
  }
  TableReading reading;
  reading.columns = KeptColumns(options);
  reading.file = file;
  Dataset result;
  Status status = IsTtc(text, source, options.format)
                      ? ParseTtcTable(text, source, reading, &result)
                      : ParseCsvTable(text, source, options.csv, reading, &result);
  if (status.ok()) status = ApplyUnitsAndAxes(options, &result);
  if (!status.ok()) return status;
  *dataset = std::move(result);
  return Status::Ok();
}

}  // namespace

const char* DataFormatToString(DataFormat format) {
  switch (format) {
    case DataFormat::kAuto: return "auto";
    case DataFormat::kCsv: return "csv";
    case DataFormat::kTtc: return "ttc";
    case DataFormat::kMat: return "mat";
  }
  return "?";
}

bool StringToDataFormat(const std::string& text, DataFormat* format) {
  return EnumFromName(text,
                      {DataFormat::kAuto, DataFormat::kCsv, DataFormat::kTtc, DataFormat::kMat},
                      DataFormatToString, format);
}

bool DataFileOptions::IsValid(std::string* error) const { return csv.IsValid(error); }

Status ParseDataFile(const std::string& text, const std::string& source,
                     const DataFileOptions& options, Dataset* dataset) {
  return ParseDataText(text, source, options, nullptr, dataset);
}

Status ReadDataFile(const std::string& path, const DataFileOptions& options, Dataset* dataset) {
  const bool standard_input = path == "-";
  if (!standard_input && IsMatByName(path, options.format)) {
    return ReadMatDataFile(path, options, dataset);
  }
  FileText file;
  Status status = file.Open(standard_input ? "/dev/stdin" : path);
  if (!status.ok()) return status;
  // matio reads by the path, so only a regular file can be read again (a
  // pipe's bytes are gone: ParseDataText refuses them).
  if (!standard_input && options.format == DataFormat::kAuto && LooksLikeMat(file.text()) &&
      IsRegularFile(path)) {
    return ReadMatDataFile(path, options, dataset);
  }
  return ParseDataText(file.text(), standard_input ? kStandardInputName : path, options, &file,
                       dataset);
}

}  // namespace tirefit
