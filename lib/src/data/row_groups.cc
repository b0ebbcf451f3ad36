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

namespace {

// Up to this many distinct values are found by scanning those seen so far
// (rig data hold a few nominal levels); beyond, the values are sorted.
constexpr size_t kFewDistinct = 32;

// The distinct values of `values` in ascending order (NaN last, each NaN
// apart) with their counts, and, when they were found by scanning, per row
// the index of its value among them.
struct DistinctValues {
  std::vector<double> values;
  std::vector<int64_t> counts;
  std::vector<int32_t> of_row;  // empty when sorted
};

// DistinctValues by scanning, or false beyond kFewDistinct values or at a
// NaN: each row's value is looked for among those seen, from the last
// row's on (rows come in runs of one condition, or cycle through the
// conditions in order), then the few found are sorted.
bool ScanFewDistinct(const std::vector<double>& values, DistinctValues* distinct) {
  std::vector<double> seen;  // in order of first appearance
  std::vector<int32_t>& of_row = distinct->of_row;
  of_row.clear();
  of_row.reserve(values.size());  // no page touched before a row is scanned
  int32_t last = -1;
  for (size_t r = 0; r < values.size(); ++r) {
    const double v = values[r];
    if (std::isnan(v)) return false;
    if (last < 0 || seen[static_cast<size_t>(last)] != v) {
      const auto after = seen.begin() + (last + 1);
      auto found = std::find(after, seen.end(), v);
      if (found == seen.end()) {
        const auto before = std::find(seen.begin(), after, v);
        if (before != after) found = before;
      }
      last = static_cast<int32_t>(found - seen.begin());
      if (static_cast<size_t>(last) == seen.size()) {
        if (seen.size() == kFewDistinct) return false;
        seen.push_back(v);
      }
    }
    of_row.push_back(last);
  }
  std::vector<int32_t> order(seen.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int32_t>(i);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    return seen[static_cast<size_t>(a)] < seen[static_cast<size_t>(b)];
  });
  std::vector<int32_t> rank(seen.size());
  distinct->values.clear();
  for (size_t i = 0; i < order.size(); ++i) {
    rank[static_cast<size_t>(order[i])] = static_cast<int32_t>(i);
    distinct->values.push_back(seen[static_cast<size_t>(order[i])]);
  }
  distinct->counts.assign(seen.size(), 0);
  for (int32_t& index : of_row) {
    index = rank[static_cast<size_t>(index)];
    ++distinct->counts[static_cast<size_t>(index)];
  }
  return true;
}

// DistinctValues of any values, sorted (NaN last: a strict weak order even
// for values no caller should pass); no of_row.
DistinctValues SortDistinct(const std::vector<double>& values) {
  DistinctValues distinct;
  std::vector<double> sorted = values;
  const auto before = [](double a, double b) { return !std::isnan(a) && (std::isnan(b) || a < b); };
  std::sort(sorted.begin(), sorted.end(), before);
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (i > 0 && sorted[i] == sorted[i - 1]) {
      ++distinct.counts.back();
    } else {
      distinct.values.push_back(sorted[i]);
      distinct.counts.push_back(1);
    }
  }
  return distinct;
}

// The value of rank `rank` (from 0) among the values of distinct indices
// [begin, ...), counted with their multiplicities.
double ValueAtRank(const DistinctValues& distinct, size_t begin, int64_t rank) {
  size_t i = begin;
  while (rank >= distinct.counts[i]) rank -= distinct.counts[i++];
  return distinct.values[i];
}

}  // namespace

std::vector<double> ClusterLevels(const std::vector<double>& values, double tolerance,
                                  std::vector<int32_t>* level) {
  DistinctValues distinct;
  const bool scanned = ScanFewDistinct(values, &distinct);
  if (!scanned) distinct = SortDistinct(values);
  // Clusters of neighbouring distinct values no more than `tolerance` apart
  // (equal values are 0 apart: the same clusters as of the sorted values).
  std::vector<double> levels;
  std::vector<double> lowest;  // per cluster, its first value
  std::vector<int32_t> cluster_of(distinct.values.size());
  for (size_t begin = 0; begin < distinct.values.size();) {
    size_t end = begin + 1;
    int64_t n = distinct.counts[begin];
    while (end < distinct.values.size() &&
           distinct.values[end] - distinct.values[end - 1] <= tolerance) {
      n += distinct.counts[end++];
    }
    levels.push_back(n % 2 == 1 ? ValueAtRank(distinct, begin, n / 2)
                                : 0.5 * (ValueAtRank(distinct, begin, n / 2 - 1) +
                                         ValueAtRank(distinct, begin, n / 2)));
    lowest.push_back(distinct.values[begin]);
    for (size_t i = begin; i < end; ++i) cluster_of[i] = static_cast<int32_t>(levels.size()) - 1;
    begin = end;
  }
  level->resize(values.size());
  for (size_t r = 0; r < values.size(); ++r) {
    if (scanned) {
      (*level)[r] = cluster_of[static_cast<size_t>(distinct.of_row[r])];
      continue;
    }
    // The last cluster whose lowest value is not above values[r], found by
    // bisection among the clusters (not the distinct values, which for a
    // measured load are about as many as the rows); a NaN: the last
    // cluster, where the sort put it.
    const auto after = std::upper_bound(lowest.begin(), lowest.end(), values[r]);
    (*level)[r] = std::isnan(values[r]) ? static_cast<int32_t>(lowest.size()) - 1
                                        : static_cast<int32_t>(after - lowest.begin()) - 1;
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
    std::vector<std::vector<int32_t>> next;
    if (levels.empty()) {  // the first key: its levels, each of which occurs, are the combinations
      for (int32_t l = 0; l < static_cast<int32_t>(found.size()); ++l) next.push_back({l});
      combination = std::move(level);
    } else {
      const int64_t size = static_cast<int64_t>(found.size());
      std::unordered_map<int64_t, int32_t> dense;  // old id · size + level -> new id
      for (size_t r = 0; r < n; ++r) {
        const auto inserted =
            dense.emplace(combination[r] * size + level[r], static_cast<int32_t>(next.size()));
        if (inserted.second) {
          next.push_back(combinations[static_cast<size_t>(combination[r])]);
          next.back().push_back(level[r]);
        }
        combination[r] = inserted.first->second;
      }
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
