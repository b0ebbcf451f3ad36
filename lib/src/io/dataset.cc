#include "tirefit/io/dataset.h"

namespace tirefit {

Status Dataset::AddColumn(const std::string& name, std::vector<double> values) {
  if (FindColumn(name) >= 0) {
    return Status::InvalidInput(source_ + ": column '" + name + "' given twice");
  }
  if (!columns_.empty() && values.size() != columns_[0].size()) {
    return Status::InvalidInput(source_ + ": column '" + name + "' has " +
                                std::to_string(values.size()) + " rows, the others " +
                                std::to_string(columns_[0].size()));
  }
  names_.push_back(name);
  columns_.push_back(std::move(values));
  units_.emplace_back();
  unit_origins_.emplace_back();
  return Status::Ok();
}

void Dataset::SetUnit(int index, std::string unit, std::string origin) {
  units_[static_cast<size_t>(index)] = std::move(unit);
  unit_origins_[static_cast<size_t>(index)] = std::move(origin);
}

int Dataset::FindColumn(const std::string& name) const {
  for (int i = 0; i < num_columns(); ++i) {
    if (names_[i] == name) return i;
  }
  return -1;
}

std::string Dataset::ColumnList() const {
  std::string list;
  for (const std::string& name : file_column_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::string Dataset::RowLocation(int64_t row) const {
  return source_ + ":" + std::to_string(line(row));
}

void Dataset::KeepRows(const std::vector<int64_t>& rows) {
  std::vector<int64_t> lines;
  lines.reserve(rows.size());
  for (int64_t r : rows) lines.push_back(line(r));
  for (std::vector<double>& column : columns_) {
    // In place: rows ascend, so each kept value moves down or stays.
    for (size_t i = 0; i < rows.size(); ++i) column[i] = column[static_cast<size_t>(rows[i])];
    column.resize(rows.size());
  }
  lines_ = std::move(lines);
}

}  // namespace tirefit
