#ifndef TIREFIT_DATA_ROW_GROUPS_H_
#define TIREFIT_DATA_ROW_GROUPS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tirefit/data/tire_data.h"
#include "tirefit/models/model_info.h"
#include "tirefit/status.h"

namespace tirefit {

/// How rows are binned by operating condition: per condition input, the
/// largest gap between neighbouring values (sorted) that still joins them
/// into one level. SI units, as TireData holds them. A tolerance of 0 bins
/// by exact equality.
struct BinOptions {
  double fz = 200.0;                   ///< Load, N: rig loads jitter by some 10 N about their set point.
  double gamma = 0.00872664625997165;  ///< Camber, rad (0.5°).
  double p = 5000.0;                   ///< Inflation pressure, Pa (5 kPa).
  /// A bin with fewer rows is too small to show a curve (to fit, or to
  /// judge a peak by): SmallGroups lists it and the reports say so.
  int64_t min_rows = 10;

  /// The tolerance of condition input `name` ("fz", "gamma" or "p").
  double tolerance(const std::string& name) const;
  /// Every tolerance finite and ≥ 0, min_rows ≥ 1.
  bool IsValid(std::string* error) const;
};

/// Parses "fz:200,gamma:0.005,p:5000" (the --bin-tolerance flag, SI units)
/// into the tolerances it names; the others keep their values in `options`.
Status ParseBinTolerances(const std::string& spec, BinOptions* options);

/// Rows binned by operating condition: load, camber and pressure (those of
/// the inputs "fz", "gamma" and "p" the model has). Each input's nominal
/// levels come from the data (ClusterLevels); a bin is one combination of
/// levels that occurs, the sweeps of one condition. An input with a single
/// level (the same on every row, an absent one, say) is no key. The bins
/// judge the error near each curve's peak and carry the per-group
/// statistics.
struct RowGroups {
  std::vector<std::string> key_names;      ///< The condition inputs, e.g. {"fz", "gamma"}.
  std::vector<std::vector<double>> keys;   ///< Per group, the nominal levels of key_names.
  std::vector<int32_t> group;              ///< Per row, its group.
  std::vector<int64_t> rows;               ///< Per group, its number of rows.

  int32_t count() const { return static_cast<int32_t>(keys.size()); }
};

/// One-dimensional clustering of `values` (finite) into levels: sorted, the
/// values split wherever the gap between neighbours exceeds `tolerance`
/// (single linkage: a cluster may span more than the tolerance when its
/// values are chained by small gaps). A level is the median of its
/// cluster's values (the mean of the middle two for an even count), so an
/// outlier row does not move it. Returns the levels in ascending order and
/// sets `level[r]` to the level of values[r]. O(n log n).
std::vector<double> ClusterLevels(const std::vector<double>& values, double tolerance,
                                  std::vector<int32_t>* level);

/// Bins the rows of `data` by the levels of the condition inputs, the bins
/// in order of first appearance (one bin of every row when no input varies
/// beyond its tolerance). With every tolerance 0, rows of exactly equal
/// conditions share a bin. O(n log n).
RowGroups GroupRows(const TireData& data, const ModelInfo& model,
                    const BinOptions& options = BinOptions());

/// The groups with fewer than `min_rows` rows, in group order.
std::vector<int32_t> SmallGroups(const RowGroups& groups, int64_t min_rows);

/// "fz=4000 gamma=0.0349": the levels `values` of the keys `names` (SI, 6
/// significant digits, as the reports' group tables print them); "all
/// rows" when there is no key.
std::string ConditionLabel(const std::vector<std::string>& names, const std::vector<double>& values);

/// ConditionLabel of group `g`'s key.
std::string GroupName(const RowGroups& groups, int32_t g);

/// Per group, its sweeps: runs of consecutive rows (in file order) of the
/// group over which `slip` takes more than one value. A group whose rows
/// never leave it is one sweep if its slip varies.
std::vector<int32_t> CountSweeps(const RowGroups& groups, const std::vector<double>& slip);

}  // namespace tirefit

#endif  // TIREFIT_DATA_ROW_GROUPS_H_
