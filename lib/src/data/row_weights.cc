#include "tirefit/data/row_weights.h"

#include <cmath>

#include "util/enum_names.h"
#include "util/numbers.h"
#include "util/split.h"

namespace tirefit {

const char* BinWeightingToString(BinWeighting weighting) {
  switch (weighting) {
    case BinWeighting::kNone: return "none";
    case BinWeighting::kEqual: return "equal";
    case BinWeighting::kPeak: return "peak";
  }
  return "none";
}

bool StringToBinWeighting(const std::string& text, BinWeighting* weighting) {
  return EnumFromName(text, {BinWeighting::kNone, BinWeighting::kEqual, BinWeighting::kPeak},
                      BinWeightingToString, weighting);
}

Status ReadWeightColumn(const Dataset& dataset, const std::string& column, TireData* data) {
  const int index = dataset.FindColumn(column);
  if (index < 0) {
    return Status::InvalidInput("--weights: " + dataset.source() + " has no column '" + column +
                                "' (columns: " + dataset.ColumnList() + ")");
  }
  const std::vector<double>& values = dataset.column(index);
  if (static_cast<int64_t>(values.size()) != data->num_rows()) {
    return Status::InvalidInput("--weights: column '" + column + "' has " +
                                std::to_string(values.size()) + " rows, the data " +
                                std::to_string(data->num_rows()));
  }
  double sum = 0.0;
  for (size_t r = 0; r < values.size(); ++r) {
    if (!(values[r] >= 0.0) || !std::isfinite(values[r])) {
      return Status::InvalidInput(data->RowLocation(static_cast<int64_t>(r)) + ": weight " + column +
                                  " = " + FormatShortest(values[r]) +
                                  " (a weight must be finite and >= 0)");
    }
    sum += values[r];
  }
  if (!(sum > 0.0)) {
    return Status::InvalidInput("--weights: every weight in column '" + column + "' of " +
                                dataset.source() + " is 0");
  }
  data->weights = values;
  data->weight_column = column;
  return Status::Ok();
}

Status ParseChannelWeights(const std::string& spec, std::map<std::string, double>* weights) {
  weights->clear();
  for (const std::string& item : SplitList(spec)) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos || colon == 0) {
      return Status::InvalidInput("--channel-weights: '" + item + "' is not CHANNEL:WEIGHT");
    }
    const std::string name = item.substr(0, colon);
    double weight = 0.0;
    Status status = ParseDouble(item.substr(colon + 1), "--channel-weights: " + name, &weight);
    if (!status.ok()) return status;
    if (!(weight > 0.0)) {
      return Status::InvalidInput("--channel-weights: the weight of " + name + " = " +
                                  FormatShortest(weight) + " must be finite and > 0");
    }
    if (!weights->emplace(name, weight).second) {
      return Status::InvalidInput("--channel-weights: channel '" + name + "' given twice");
    }
  }
  return Status::Ok();
}

Status BinWeights(const RowGroups& groups, BinWeighting weighting, const std::vector<double>& peaks,
                  std::vector<double>* weights) {
  weights->clear();
  if (weighting == BinWeighting::kNone) return Status::Ok();
  std::vector<double> per_group(static_cast<size_t>(groups.count()));
  for (int32_t g = 0; g < groups.count(); ++g) {
    const size_t at = static_cast<size_t>(g);
    per_group[at] = groups.rows[at] > 0 ? 1.0 / static_cast<double>(groups.rows[at]) : 0.0;
    if (weighting != BinWeighting::kPeak) continue;
    if (!(peaks[at] > 0.0) || !std::isfinite(peaks[at])) {
      return Status::InvalidInput("--bin-weights=peak: bin " + std::to_string(g + 1) + " of " +
                                  std::to_string(groups.count()) + " measures 0 on every row: no peak to weigh it by");
    }
    per_group[at] /= peaks[at] * peaks[at];
  }
  weights->reserve(groups.group.size());
  for (int32_t g : groups.group) weights->push_back(per_group[static_cast<size_t>(g)]);
  return Status::Ok();
}

}  // namespace tirefit
