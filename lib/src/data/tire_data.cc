#include "tirefit/data/tire_data.h"

#include <cmath>

#include "tirefit/io/ttc_file.h"
#include "tirefit/io/units.h"

#include "util/numbers.h"
#include "util/split.h"

namespace tirefit {
namespace {

std::string VariableList(const ModelInfo& model) {
  std::string list;
  for (const VariableInfo& variable : model.inputs) list += variable.name + ", ";
  return list + model.ChannelList();
}

bool IsVariable(const ModelInfo& model, const std::string& name) {
  return model.FindInput(name) >= 0 || model.FindChannel(name) >= 0;
}

// The column the data hold `variable` in when --columns does not say: the
// dataset's own for it (a TTC file's SA for alpha), else the default.
const std::string& DefaultColumnOf(const Dataset& dataset, const VariableInfo& variable) {
  const auto own = dataset.variable_columns().find(variable.name);
  return own == dataset.variable_columns().end() ? variable.default_column : own->second;
}

// The column that holds `variable`, or -1 when the data have none (an error
// when the column was mapped by hand).
Status FindColumnOf(const Dataset& dataset, const VariableInfo& variable, const ColumnMap& columns,
                    bool required, int* index) {
  const auto mapped = columns.find(variable.name);
  const std::string name =
      mapped == columns.end() ? DefaultColumnOf(dataset, variable) : mapped->second;
  *index = dataset.FindColumn(name);
  if (*index >= 0 || (mapped == columns.end() && !required)) return Status::Ok();
  return Status::InvalidInput(dataset.source() + ": no column '" + name + "' for variable '" +
                              variable.name + "' (columns: " + dataset.ColumnList() +
                              "; map one with --columns=" + variable.name + ":COLUMN)");
}

// " UNIT", or "" for a dimensionless SI unit.
std::string UnitSuffix(const std::string& unit) { return unit.empty() || unit == "1" ? "" : " " + unit; }

// The factor that takes column `index` to `variable` in SI and ISO-W: the
// unit's factor to SI times, for SAE data, the variable's sae_sign.
Status ConversionOf(const Dataset& dataset, int index, const VariableInfo& variable,
                    double* scale) {
  *scale = dataset.axes() == Axes::kSae ? variable.sae_sign : 1.0;
  const std::string& spelling = dataset.unit(index);
  if (spelling.empty()) return Status::Ok();
  Dimension wanted = Dimension::kDimensionless;
  if (!DimensionOfSiUnit(variable.unit, &wanted)) {
    return Status::InvalidInput(dataset.unit_origin(index) + ": variable '" + variable.name +
                                "' is in " + variable.unit + ", which has no unit conversion");
  }
  const std::string where = dataset.unit_origin(index) + ": column '" +
                            dataset.column_names()[static_cast<size_t>(index)] + "': ";
  Unit unit;
  if (!FindUnit(spelling, &unit)) {
    std::string known;
    for (const Unit& candidate : UnitTable()) {
      if (UnitFits(candidate.dimension, wanted)) known += (known.empty() ? "" : ", ") + candidate.spelling;
    }
    return Status::InvalidInput(where + "unknown unit '" + spelling + "' for " + variable.name +
                                " (units of " + DimensionName(wanted) + ": " + known + ")");
  }
  if (!UnitFits(unit.dimension, wanted)) {
    return Status::InvalidInput(where + "unit '" + spelling + "' is " +
                                DimensionName(unit.dimension) + ", but " + variable.name + " is " +
                                DimensionName(wanted) + " (" + variable.unit + ")");
  }
  *scale *= unit.to_si;
  return Status::Ok();
}

// Checks every value of `values` (column `column` times `scale`) against
// the range of `variable`; the message gives the file's value too when it
// differs.
Status CheckRange(const Dataset& dataset, int column, const VariableInfo& variable, double scale,
                  const std::vector<double>& values) {
  for (size_t r = 0; r < values.size(); ++r) {
    const double value = values[r];
    if (std::isfinite(value) && value >= variable.min && value <= variable.max) continue;
    std::string converted;  // "-1.6 rad (from 92 deg in SAE axes)"
    if (scale != 1.0) {
      converted = UnitSuffix(variable.unit) + " (from " +
                  FormatShortest(dataset.column(column)[r]) + UnitSuffix(dataset.unit(column)) +
                  (dataset.axes() == Axes::kSae ? " in SAE axes" : "") + ")";
    }
    // A .mat channel can hold NaN or infinity (a text file cannot).
    const std::string why = std::isfinite(value) ? " is outside " + FormatShortest(variable.min) +
                                                       ".." + FormatShortest(variable.max) + " " +
                                                       variable.unit
                                                 : " is not a finite number";
    return Status::InvalidInput(dataset.RowLocation(static_cast<int64_t>(r)) + ": column '" +
                                dataset.column_names()[column] + "': " + variable.name + " = " +
                                FormatShortest(value) + converted + why);
  }
  return Status::Ok();
}

// Reads `variable` into `values` (SI, ISO-W) and `column_name`; leaves
// both empty when the data have no such column and it may be absent.
// Notes the column's unit in `reading`.
Status ReadVariable(const Dataset& dataset, const VariableInfo& variable, const ColumnMap& columns,
                    bool required, std::vector<double>* values, std::string* column_name,
                    DataReading* reading) {
  int index = -1;
  double scale = 1.0;
  Status status = FindColumnOf(dataset, variable, columns, required, &index);
  if (!status.ok() || index < 0) return status;
  status = ConversionOf(dataset, index, variable, &scale);
  if (!status.ok()) return status;
  *values = dataset.column(index);
  if (scale != 1.0) {
    for (double& value : *values) value *= scale;
  }
  status = CheckRange(dataset, index, variable, scale, *values);
  if (!status.ok()) return status;
  *column_name = dataset.column_names()[index];
  if (!dataset.unit(index).empty()) reading->units.emplace_back(*column_name, dataset.unit(index));
  return Status::Ok();
}

}  // namespace

std::string DescribeReading(const DataReading& reading) {
  std::string text = reading.format + ", " + AxesDisplayName(reading.axes);
  if (reading.axes != Axes::kIsoW) text += " -> ISO-W";
  if (reading.units.empty()) return text + ", SI";
  for (size_t k = 0; k < reading.units.size(); ++k) {
    text += (k == 0 ? "; " : ", ") + reading.units[k].first + " " + reading.units[k].second;
  }
  return text;
}

int64_t TireData::num_rows() const {
  if (!inputs.empty()) return static_cast<int64_t>(inputs[0].size());
  for (const std::vector<double>& channel : channels) {
    if (!channel.empty()) return static_cast<int64_t>(channel.size());
  }
  return 0;
}

int64_t TireData::Line(int64_t row) const {
  return lines.empty() ? first_line + row : lines[static_cast<size_t>(row)];
}

std::string TireData::RowLocation(int64_t row) const { return source + ":" + std::to_string(Line(row)); }

Status ParseColumnMap(const std::string& spec, const ModelInfo& model, ColumnMap* columns) {
  columns->clear();
  for (const std::string& item : SplitList(spec)) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == item.size()) {
      return Status::InvalidInput("--columns: '" + item + "' is not VAR:COLUMN");
    }
    const std::string variable = item.substr(0, colon);
    if (!IsVariable(model, variable)) {
      return Status::InvalidInput("--columns: model " + model.name + " has no variable '" +
                                  variable + "' (variables: " + VariableList(model) + ")");
    }
    if (!columns->emplace(variable, item.substr(colon + 1)).second) {
      return Status::InvalidInput("--columns: variable '" + variable + "' mapped twice");
    }
  }
  return Status::Ok();
}

std::vector<std::string> ColumnsForModel(const ModelInfo& model, const ColumnMap& columns) {
  std::vector<std::string> names;
  auto add = [&](const VariableInfo& variable) {
    const auto mapped = columns.find(variable.name);
    if (mapped != columns.end()) {
      names.push_back(mapped->second);
      return;
    }
    names.push_back(variable.default_column);
    const auto ttc = TtcVariableColumns().find(variable.name);
    if (ttc != TtcVariableColumns().end()) names.push_back(ttc->second);
  };
  for (const VariableInfo& input : model.inputs) add(input);
  for (const VariableInfo& channel : model.channels) add(channel);
  return names;
}

Status MakeTireData(const Dataset& dataset, const ModelInfo& model, const ColumnMap& columns,
                    TireData* data) {
  for (const auto& [variable, column] : columns) {
    if (!IsVariable(model, variable)) {
      return Status::InvalidInput("model " + model.name + " has no variable '" + variable + "'");
    }
  }
  // A file read for the model's columns keeps none when it has none of
  // them: then the missing column is the error (ReadVariable), not the rows.
  if (dataset.num_rows() == 0 && dataset.num_columns() > 0) {
    return Status::InvalidInput(dataset.source() + ": no data rows");
  }
  TireData result;
  result.source = dataset.source();
  result.first_line = dataset.first_line();
  result.lines = dataset.lines();
  result.dataset_columns = dataset.file_column_names();
  result.reading.format = dataset.format();
  result.reading.axes = dataset.axes();
  const size_t n = static_cast<size_t>(dataset.num_rows());
  for (const VariableInfo& input : model.inputs) {
    std::vector<double> values;
    std::string column;
    Status status = ReadVariable(dataset, input, columns, std::isnan(input.absent_value), &values,
                                 &column, &result.reading);
    if (!status.ok()) return status;
    if (column.empty()) values.assign(n, input.absent_value);
    result.inputs.push_back(std::move(values));
    result.input_columns.push_back(column);
  }
  for (const VariableInfo& channel : model.channels) {
    std::vector<double> values;
    std::string column;
    Status status =
        ReadVariable(dataset, channel, columns, false, &values, &column, &result.reading);
    if (!status.ok()) return status;
    result.channels.push_back(std::move(values));
    result.channel_columns.push_back(column);
  }
  *data = std::move(result);
  return Status::Ok();
}

TireData SubsampleRows(const TireData& data, int64_t max_rows) {
  const int64_t n = data.num_rows();
  if (max_rows <= 0 || n <= max_rows) return data;
  const int64_t step = (n + max_rows - 1) / max_rows;
  std::vector<int64_t> rows;
  for (int64_t k = 0; k * step < n; ++k) {
    const int64_t row = k * step + k % step;
    if (row < n) rows.push_back(row);
  }
  return SelectRows(data, rows);
}

TireData SelectRows(const TireData& data, const std::vector<int64_t>& rows) {
  auto pick = [&rows](const std::vector<double>& column) {
    std::vector<double> picked;
    if (column.empty()) return picked;  // a channel the data do not measure
    picked.reserve(rows.size());
    for (int64_t r : rows) picked.push_back(column[static_cast<size_t>(r)]);
    return picked;
  };
  // The columns are picked, not copied and then thinned: a copy of every
  // row would cost more in fresh pages than the selection saves.
  TireData selection;
  selection.source = data.source;
  selection.first_line = data.first_line;
  selection.input_columns = data.input_columns;
  selection.channel_columns = data.channel_columns;
  selection.dataset_columns = data.dataset_columns;
  selection.reading = data.reading;
  for (const std::vector<double>& column : data.inputs) selection.inputs.push_back(pick(column));
  for (const std::vector<double>& column : data.channels) selection.channels.push_back(pick(column));
  selection.weights = pick(data.weights);
  selection.weight_column = data.weight_column;
  for (int64_t r : rows) selection.lines.push_back(data.Line(r));
  return selection;
}

}  // namespace tirefit
