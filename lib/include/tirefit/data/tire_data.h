#ifndef TIREFIT_DATA_TIRE_DATA_H_
#define TIREFIT_DATA_TIRE_DATA_H_

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tirefit/io/axes.h"
#include "tirefit/io/dataset.h"
#include "tirefit/models/model_info.h"
#include "tirefit/status.h"

namespace tirefit {

/// Which dataset column feeds each model variable, input or channel ("x",
/// "fz", "alpha", "fy", ...). Variables not named take the model's default
/// column.
using ColumnMap = std::map<std::string, std::string>;

/// How the columns a TireData holds were read, for reports.
struct DataReading {
  std::string format = "CSV";  ///< Dataset::format: "CSV", "TTC".
  Axes axes = Axes::kIsoW;     ///< The file's axes; the values are ISO-W.
  /// Each column read in a unit of its own (converted to SI), in model
  /// variable order: {"SA", "deg"}, {"FZ", "N"}.
  std::vector<std::pair<std::string, std::string>> units;
};

/// "TTC, SAE -> ISO-W; SA deg, FZ N" (or "CSV, ISO-W, SI").
std::string DescribeReading(const DataReading& reading);

/// Measurements laid out for one model, by column: one column per model
/// input (ModelInfo::inputs order) and one per channel the data measure.
/// Values are SI. Row r came from line `first_line + r` of `source`, or
/// line `lines[r]` for a subsample.
struct TireData {
  std::string source;
  int64_t first_line = 2;
  /// The line of each row when the rows are some of the file's (a --where
  /// filter of the dataset, SubsampleRows, SelectRows); empty otherwise.
  std::vector<int64_t> lines;
  /// inputs[k][r]: input k of row r. An input the data do not have holds
  /// the model's absent_value on every row.
  std::vector<std::vector<double>> inputs;
  /// The dataset column each input was read from; "" when it was absent.
  std::vector<std::string> input_columns;
  /// channels[c][r]: the measured value of channel c in row r; an empty
  /// vector when the data do not measure channel c.
  std::vector<std::vector<double>> channels;
  /// The dataset column each channel was read from; "" when not measured.
  std::vector<std::string> channel_columns;
  /// Every column of the dataset, for messages that list them.
  std::vector<std::string> dataset_columns;
  /// The file's format, axes and units the columns were converted from.
  DataReading reading;
  /// weights[r]: the weight of row r (finite, >= 0; see ReadWeightColumn in
  /// data/row_weights.h); empty when every row weighs 1. A subsample or
  /// filter of the rows carries it with them.
  std::vector<double> weights;
  /// The dataset column `weights` was read from; "" when unweighted.
  std::string weight_column;

  int64_t num_rows() const;
  bool measures(int channel) const { return !channels[static_cast<size_t>(channel)].empty(); }
  /// The line of `source` that row r came from.
  int64_t Line(int64_t row) const;
  /// "source:line" of row r, for messages.
  std::string RowLocation(int64_t row) const;
};

/// Picks the model's variables out of `dataset`, converts them to SI and
/// ISO-W, and checks them. A variable is read from the column `columns`
/// maps it to, else the one the dataset names for it
/// (Dataset::variable_columns), else its default column. Every mapped
/// column must exist, no variable may be mapped twice or be unknown. A
/// column with a unit (Dataset::unit) is multiplied by the unit's factor to
/// SI; an unknown unit or one of another dimension than the variable's
/// (a force on a slip angle) is refused naming where the unit was given
/// (Dataset::unit_origin). Data in SAE axes are multiplied by each
/// variable's sae_sign. Every converted value must lie inside its
/// variable's accepted range (a load outside 0..1 MN, |α| > 90°, is refused
/// with the file and line, the converted value and the file's). A required input
/// without its column is an error naming the columns there are; an optional
/// one takes its absent value. Channels without their column are simply not
/// measured.
Status MakeTireData(const Dataset& dataset, const ModelInfo& model, const ColumnMap& columns,
                    TireData* data);

/// Parses "VAR:COLUMN,VAR:COLUMN" (the --columns flag) into `columns`,
/// checking the variable names against `model`.
Status ParseColumnMap(const std::string& spec, const ModelInfo& model, ColumnMap* columns);

/// The dataset columns MakeTireData may read for `model` under `columns`:
/// each variable's mapped column, or else both its default column and the
/// TTC channel that stands for it (TtcVariableColumns), since the file's
/// format is not known yet. For DataFileOptions::columns, so that a reader
/// keeps only these.
std::vector<std::string> ColumnsForModel(const ModelInfo& model, const ColumnMap& columns);

/// At most `max_rows` rows of `data` spread evenly through it, for the quick
/// fits that seed a full one (every row when it has no more, or when
/// `max_rows` ≤ 0): one row from each window of s = ⌈n/max_rows⌉
/// consecutive rows, the k-th window's row at offset k mod s, so that data
/// laid out in sweeps of any length, s included, keep every point of their
/// sweeps rather than the same one s rows apart.
TireData SubsampleRows(const TireData& data, int64_t max_rows);

/// The rows `rows` (indices into `data`) of every column, each still naming
/// its file line (TireData::lines).
TireData SelectRows(const TireData& data, const std::vector<int64_t>& rows);

}  // namespace tirefit

#endif  // TIREFIT_DATA_TIRE_DATA_H_
