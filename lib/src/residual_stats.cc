#include "tirefit/residual_stats.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace tirefit {

ResidualStats ComputeResidualStats(const Model& model, const std::vector<double>& params,
                                   const FitData& data) {
  ResidualStats stats;
  const int64_t n = data.num_rows();
  // Largest |y| for each load: the "peak" of that load's curve.
  std::unordered_map<double, double> peak_by_load;
  for (int64_t r = 0; r < n; ++r) {
    const double load = data.load_input < 0 ? 0.0 : data.row_inputs(r)[data.load_input];
    double& peak = peak_by_load[load];
    peak = std::max(peak, std::abs(data.y[static_cast<size_t>(r)]));
  }
  for (int64_t r = 0; r < n; ++r) {
    const double y = data.y[static_cast<size_t>(r)];
    const double residual = y - model.Evaluate(params.data(), data.row_inputs(r));
    stats.chi2 += residual * residual;
    stats.max_abs_error = std::max(stats.max_abs_error, std::abs(residual));
    const double load = data.load_input < 0 ? 0.0 : data.row_inputs(r)[data.load_input];
    const double peak = peak_by_load[load];
    if (peak > 0.0 && std::abs(y) >= 0.8 * peak) {
      stats.max_percent_error_near_peak =
          std::max(stats.max_percent_error_near_peak, 100.0 * std::abs(residual) / std::abs(y));
    }
  }
  stats.rms = n > 0 ? std::sqrt(stats.chi2 / static_cast<double>(n)) : 0.0;
  return stats;
}

}  // namespace tirefit
