#include "tirefit/data/row_groups.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "util/numbers.h"
#include "util/split.h"

namespace tirefit {
namespace {

constexpr const char* kConditions[] = {"fz", "gamma", "p"};

}  // namespace

double BinOptions::tolerance(const std::string& name) const {
  if (name == "fz") return fz;
  if (name == "gamma") return gamma;
  return p;
}

bool BinOptions::IsValid(std::string* error) const {
  for (const char* name : kConditions) {
    const double value = tolerance(name);
    if (!std::isfinite(value) || value < 0.0) {
      *error = std::string("bin tolerance of ") + name + " = " + FormatShortest(value) +
               " must be finite and >= 0";
      return false;
    }
  }
  if (min_rows < 1) {
    *error = "min_rows of a bin = " + std::to_string(min_rows) + " must be >= 1";
    return false;
  }
  return true;
}

Status ParseBinTolerances(const std::string& spec, BinOptions* options) {
  BinOptions parsed = *options;
  for (const std::string& item : SplitList(spec)) {
    const size_t colon = item.find(':');
    const std::string name = item.substr(0, colon);
    double* tolerance = name == "fz" ? &parsed.fz : name == "gamma" ? &parsed.gamma
                                                : name == "p"       ? &parsed.p
                                                                    : nullptr;
    if (colon == std::string::npos || tolerance == nullptr) {
      return Status::InvalidInput("--bin-tolerance: '" + item +
                                  "' is not fz:N, gamma:RAD or p:PA");
    }
    Status status = ParseDouble(item.substr(colon + 1), "--bin-tolerance: " + name, tolerance);
    if (!status.ok()) return status;
    if (*tolerance < 0.0) {
      return Status::InvalidInput("--bin-tolerance: " + name + " must be >= 0, not " +
                                  item.substr(colon + 1));
    }
  }
  *options = parsed;
  return Status::Ok();
}

std::vector<double> ClusterLevels(const std::vector<double>& values, double tolerance,
                                  std::vector<int32_t>* level) {
  // The values sorted (NaN last: a strict weak order even for values no
  // caller should pass), then each row's level found among the clusters'
  // lowest values by bisection: cheaper than sorting row indices.
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end(), [](double a, double b) {
    return !std::isnan(a) && (std::isnan(b) || a < b);
  });
  std::vector<double> levels;
  std::vector<double> lowest;  // per cluster, its first value
  for (size_t begin = 0; begin < sorted.size();) {
    size_t end = begin + 1;
    while (end < sorted.size() && sorted[end] - sorted[end - 1] <= tolerance) ++end;
    const size_t middle = begin + (end - begin) / 2;
    levels.push_back((end - begin) % 2 == 1 ? sorted[middle]
                                            : 0.5 * (sorted[middle - 1] + sorted[middle]));
    lowest.push_back(sorted[begin]);
    begin = end;
  }
  level->resize(values.size());
  for (size_t r = 0; r < values.size(); ++r) {
    // The last cluster whose lowest value is not above values[r] (NaN: the
    // last cluster, where the sort put it).
    const auto after = std::upper_bound(lowest.begin(), lowest.end(), values[r]);
    const size_t cluster = std::isnan(values[r]) ? lowest.size() - 1
                                                 : static_cast<size_t>(after - lowest.begin()) - 1;
    (*level)[r] = static_cast<int32_t>(cluster);
  }
  return levels;
}

RowGroups GroupRows(const TireData& data, const ModelInfo& model, const BinOptions& options) {
  RowGroups groups;
  const size_t n = static_cast<size_t>(data.num_rows());
  // Per row, the combination of levels it has so far, as a dense id into
  // `combinations` (each: the level index of every key so far).
  std::vector<int32_t> combination(n, 0);
  std::vector<std::vector<int32_t>> combinations(1);
  std::vector<std::vector<double>> levels;  // per key
  for (const char* name : kConditions) {
    const int k = model.FindInput(name);
    if (k < 0) continue;
    std::vector<int32_t> level;
    std::vector<double> found =
        ClusterLevels(data.inputs[static_cast<size_t>(k)], options.tolerance(name), &level);
    if (found.size() < 2) continue;  // one level says nothing
    const int64_t size = static_cast<int64_t>(found.size());
    std::unordered_map<int64_t, int32_t> dense;  // old id · size + level -> new id
    std::vector<std::vector<int32_t>> next;
    for (size_t r = 0; r < n; ++r) {
      const auto inserted =
          dense.emplace(combination[r] * size + level[r], static_cast<int32_t>(next.size()));
      if (inserted.second) {
        next.push_back(combinations[static_cast<size_t>(combination[r])]);
        next.back().push_back(level[r]);
      }
      combination[r] = inserted.first->second;
    }
    combinations = std::move(next);
    levels.push_back(std::move(found));
    groups.key_names.push_back(name);
  }
  // The bins in order of first appearance.
  std::vector<int32_t> group_of(combinations.size(), -1);
  groups.group.resize(n);
  for (size_t r = 0; r < n; ++r) {
    int32_t& g = group_of[static_cast<size_t>(combination[r])];
    if (g < 0) {
      g = groups.count();
      std::vector<double> key;
      const std::vector<int32_t>& at = combinations[static_cast<size_t>(combination[r])];
      for (size_t i = 0; i < levels.size(); ++i) key.push_back(levels[i][static_cast<size_t>(at[i])]);
      groups.keys.push_back(std::move(key));
      groups.rows.push_back(0);
    }
    groups.group[r] = g;
    ++groups.rows[static_cast<size_t>(g)];
  }
  return groups;
}

std::vector<int32_t> SmallGroups(const RowGroups& groups, int64_t min_rows) {
  std::vector<int32_t> small;
  for (int32_t g = 0; g < groups.count(); ++g) {
    if (groups.rows[static_cast<size_t>(g)] < min_rows) small.push_back(g);
  }
  return small;
}

std::string ConditionLabel(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::string label;
  for (size_t k = 0; k < names.size(); ++k) {
    char value[32];
    std::snprintf(value, sizeof(value), "%.6g", values[k]);
    label += (label.empty() ? "" : " ") + names[k] + "=" + value;
  }
  return label.empty() ? "all rows" : label;
}

std::string GroupName(const RowGroups& groups, int32_t g) {
  return ConditionLabel(groups.key_names, groups.keys[static_cast<size_t>(g)]);
}

std::vector<int32_t> CountSweeps(const RowGroups& groups, const std::vector<double>& slip) {
  std::vector<int32_t> sweeps(static_cast<size_t>(groups.count()), 0);
  const size_t n = groups.group.size();
  for (size_t begin = 0; begin < n;) {
    size_t end = begin + 1;
    bool varies = false;
    while (end < n && groups.group[end] == groups.group[begin]) {
      varies = varies || slip[end] != slip[begin];
      ++end;
    }
    if (varies) ++sweeps[static_cast<size_t>(groups.group[begin])];
    begin = end;
  }
  return sweeps;
}

}  // namespace tirefit
