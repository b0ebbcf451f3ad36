#ifndef TIREFIT_IO_DATASET_H_
#define TIREFIT_IO_DATASET_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tirefit/io/axes.h"
#include "tirefit/status.h"

namespace tirefit {

/// A table of named numeric columns of equal length, as read from a rig file
/// or made by Synthesize(). Values are in the units and axes the dataset
/// states (SI and ISO-W unless it says otherwise). Row r of a dataset read from a file
/// came from line `first_line + r` of `source`, or line `lines()[r]` once
/// rows were dropped (KeepRows), so that later checks (a load out of range,
/// say) can still name the line.
class Dataset {
 public:
  Dataset() = default;
  explicit Dataset(std::string source, int64_t first_line = 2)
      : source_(std::move(source)), first_line_(first_line) {}

  /// Appends a column. Returns kInvalidInput (and adds nothing) when the
  /// name is taken or the length differs from the columns already present.
  Status AddColumn(const std::string& name, std::vector<double> values);

  int num_columns() const { return static_cast<int>(names_.size()); }
  int64_t num_rows() const { return columns_.empty() ? 0 : static_cast<int64_t>(columns_[0].size()); }
  const std::vector<std::string>& column_names() const { return names_; }
  const std::vector<double>& column(int index) const { return columns_[index]; }
  /// Index of the named column, or -1.
  int FindColumn(const std::string& name) const;

  /// Every column of the file in its order, kept or not (a reader told to
  /// keep some, DataFileOptions::columns, checks the others but stores no
  /// values); column_names() when all were kept.
  const std::vector<std::string>& file_column_names() const {
    return file_names_.empty() ? names_ : file_names_;
  }
  void set_file_column_names(std::vector<std::string> names) { file_names_ = std::move(names); }
  /// file_column_names() as "a, b, c", for messages that list the columns.
  std::string ColumnList() const;

  /// Where the data came from (a path, or a description for synthetic data).
  const std::string& source() const { return source_; }
  /// The line of `source` that row 0 came from.
  int64_t first_line() const { return first_line_; }
  /// The line of each row once rows were dropped (KeepRows); empty before.
  const std::vector<int64_t>& lines() const { return lines_; }
  /// The line of `source` that row r came from.
  int64_t line(int64_t row) const {
    return lines_.empty() ? first_line_ + row : lines_[static_cast<size_t>(row)];
  }
  /// Keeps only `rows` (ascending row indices) of every column; each kept
  /// row still names its line.
  void KeepRows(const std::vector<int64_t>& rows);
  /// "source:line" of row r, for error messages.
  std::string RowLocation(int64_t row) const;

  /// The unit the values of column `index` are in, as the file or --units
  /// spells it ("deg", "kph", ...; see io/units.h); "" when the column is
  /// already SI. MakeTireData converts the columns it uses to SI.
  const std::string& unit(int index) const { return units_[static_cast<size_t>(index)]; }
  /// Where the unit was given, for messages: "RUN.dat:3:17", "--units".
  const std::string& unit_origin(int index) const { return unit_origins_[static_cast<size_t>(index)]; }
  void SetUnit(int index, std::string unit, std::string origin);

  /// The sign convention of the values; MakeTireData turns them to ISO-W.
  Axes axes() const { return axes_; }
  void set_axes(Axes axes) { axes_ = axes; }

  /// The file format the data were read from ("CSV", "TTC"), for reports.
  const std::string& format() const { return format_; }
  void set_format(std::string format) { format_ = std::move(format); }

  /// Column names by model variable name that take the place of a
  /// variable's own default column when --columns does not map it: a TTC
  /// file's SA for alpha, FZ for fz, ... (empty for CSV).
  const std::map<std::string, std::string>& variable_columns() const { return variable_columns_; }
  void set_variable_columns(std::map<std::string, std::string> columns) {
    variable_columns_ = std::move(columns);
  }

 private:
  std::string source_;
  int64_t first_line_ = 2;
  std::vector<int64_t> lines_;
  std::vector<std::string> names_;
  std::vector<std::string> file_names_;
  std::vector<std::vector<double>> columns_;
  std::vector<std::string> units_;
  std::vector<std::string> unit_origins_;
  Axes axes_ = Axes::kIsoW;
  std::string format_ = "CSV";
  std::map<std::string, std::string> variable_columns_;
};

}  // namespace tirefit

#endif  // TIREFIT_IO_DATASET_H_
