#include "tirefit/report/residual_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tirefit {
namespace {

// Running sums of one set of residuals; Finish turns them into statistics.
struct Accumulator {
  int64_t n = 0;
  double chi2 = 0.0;
  double max_abs = 0.0;
  double max_percent = 0.0;
  double sum_y = 0.0;
  double sum_yy = 0.0;

  // `percent`: the residual's PercentNearPeak.
  void Add(double residual, double y, double percent) {
    ++n;
    chi2 += residual * residual;
    max_abs = std::max(max_abs, std::abs(residual));
    sum_y += y;
    sum_yy += y * y;
    max_percent = std::max(max_percent, percent);
  }

  ResidualStats Finish() const {
    ResidualStats stats;
    stats.chi2 = chi2;
    stats.rms = n > 0 ? std::sqrt(chi2 / static_cast<double>(n)) : 0.0;
    stats.max_abs_error = max_abs;
    stats.max_percent_error_near_peak = max_percent;
    const double total = n > 0 ? sum_yy - sum_y * sum_y / static_cast<double>(n) : 0.0;
    stats.r2 = total > 0.0 ? 1.0 - chi2 / total : std::numeric_limits<double>::quiet_NaN();
    return stats;
  }
};

// Whether a measurement lies near its curve's peak: |y| at least 80 % of
// the largest |y| of its channel in its row group.
bool NearPeak(double y, double peak) { return peak > 0.0 && std::abs(y) >= 0.8 * peak; }

// 100·|r|/|y| near a peak, else 0: what Accumulator::Add takes. A
// quotient is formed on every row and then chosen, so that no branch
// depends on the data.
double PercentNearPeak(double residual, double y, bool near_peak) {
  const double percent = 100.0 * std::abs(residual) / (near_peak ? std::abs(y) : 1.0);
  return near_peak ? percent : 0.0;
}

// Largest |y| of each channel in each row group: the peaks of the curves.
// The current group's peak is held in a local while its rows run on.
std::vector<std::vector<double>> Peaks(const Objective& objective) {
  const RowGroups& groups = objective.groups();
  std::vector<std::vector<double>> peaks;
  for (int c : objective.channels()) {
    const std::vector<double>& y = objective.data().channels[static_cast<size_t>(c)];
    std::vector<double> peak(static_cast<size_t>(groups.count()), 0.0);
    int32_t current = groups.group.empty() ? 0 : groups.group[0];
    double largest = 0.0;
    for (size_t r = 0; r < y.size(); ++r) {
      if (groups.group[r] != current) {
        peak[static_cast<size_t>(current)] = largest;
        current = groups.group[r];
        largest = peak[static_cast<size_t>(current)];
      }
      largest = std::max(largest, std::abs(y[r]));
    }
    if (!y.empty()) peak[static_cast<size_t>(current)] = largest;
    peaks.push_back(std::move(peak));
  }
  return peaks;
}

// Rows per block: a block's residuals are computed over the threads into
// buffers that every block reuses, then added up on the calling thread in
// row order. No array of all the rows' residuals is allocated: on some VMs
// the page faults of fresh memory cost more than computing the residuals.
constexpr int64_t kBlockRows = 1 << 15;

// One channel's running sums: over all rows, per row group, and Σ w, Σ w·y,
// Σ w·y² (the weighted spread of R²).
struct ChannelSums {
  Accumulator all;
  std::vector<Accumulator> groups;
  std::array<double, 3> spread = {0.0, 0.0, 0.0};
};

// Adds rows [begin, end) of one channel: y its measurements (indexed by
// row), errors[(r − begin)·stride] the row's unweighted error, weights the
// row weights (null: 1). The sums of the current group are held in locals
// (the rows of a group mostly come together), so that each sum is one chain
// of additions in row order in registers rather than through memory.
void AddChannelRows(const double* y, const double* errors, size_t stride, const int32_t* group,
                    const std::vector<double>& peaks, const double* weights, int64_t begin,
                    int64_t end, ChannelSums* sums) {
  Accumulator all = sums->all;
  std::array<double, 3> spread = sums->spread;
  int32_t current = group[begin];
  Accumulator in_group = sums->groups[static_cast<size_t>(current)];
  for (int64_t r = begin; r < end; ++r) {
    const int32_t g = group[r];
    if (g != current) {
      sums->groups[static_cast<size_t>(current)] = in_group;
      current = g;
      in_group = sums->groups[static_cast<size_t>(g)];
    }
    const double error = errors[static_cast<size_t>(r - begin) * stride];
    const double percent =
        PercentNearPeak(error, y[r], NearPeak(y[r], peaks[static_cast<size_t>(g)]));
    all.Add(error, y[r], percent);
    in_group.Add(error, y[r], percent);
    const double w = weights == nullptr ? 1.0 : weights[r];
    spread[0] += w;
    spread[1] += w * y[r];
    spread[2] += w * y[r] * y[r];
  }
  sums->groups[static_cast<size_t>(current)] = in_group;
  sums->all = all;
  sums->spread = spread;
}

}  // namespace

ResidualStats ComputeResidualStats(const Objective& objective, const std::vector<double>& params,
                                   std::vector<ChannelStats>* channels) {
  const std::vector<double>& weights = objective.row_weights();
  const std::vector<std::vector<double>> peaks = Peaks(objective);
  const RowGroups& groups = objective.groups();
  const size_t k = objective.channels().size();
  const size_t n_groups = static_cast<size_t>(groups.count());
  const int64_t n = objective.num_rows();
  std::vector<const double*> y(k);
  for (size_t i = 0; i < k; ++i) {
    y[i] = objective.data().channels[static_cast<size_t>(objective.channels()[i])].data();
  }
  Accumulator total;
  std::vector<ChannelSums> per_channel(k);
  for (ChannelSums& sums : per_channel) sums.groups.resize(n_groups);
  const size_t block = static_cast<size_t>(std::min(kBlockRows, n)) * k;
  std::vector<double> residuals(block);
  std::vector<double> errors(block);  // unweighted and unscaled
  for (int64_t begin = 0; begin < n; begin += kBlockRows) {
    const int64_t end = std::min(begin + kBlockRows, n);
    const size_t count = static_cast<size_t>(end - begin) * k;
    objective.Residuals(params, begin, end, true, residuals.data());
    if (!weights.empty()) objective.Residuals(params, begin, end, false, errors.data());
    const std::vector<double>& unweighted = weights.empty() ? residuals : errors;
    for (size_t e = 0; e < count; ++e) errors[e] = unweighted[e] / objective.scales()[e % k];
    // Row by row, the channels of a row together: the order of
    // Objective::ChiSquare, so that χ² is bit for bit its.
    for (int64_t r = begin; r < end; ++r) {
      const size_t g = static_cast<size_t>(groups.group[static_cast<size_t>(r)]);
      for (size_t i = 0; i < k; ++i) {
        const double scale = objective.scales()[i];
        const double residual = residuals[static_cast<size_t>(r - begin) * k + i];
        const double scaled_y = scale * y[i][r];  // the objective scales both
        total.Add(residual, scaled_y,
                  PercentNearPeak(residual, scaled_y, NearPeak(y[i][r], peaks[i][g])));
      }
    }
    for (size_t i = 0; i < k; ++i) {
      AddChannelRows(y[i], errors.data() + i, k, groups.group.data(), peaks[i],
                     weights.empty() ? nullptr : weights.data(), begin, end, &per_channel[i]);
    }
  }
  if (channels != nullptr) {
    channels->clear();
    for (size_t i = 0; i < k; ++i) {
      const VariableInfo& info = objective.info().channels[static_cast<size_t>(objective.channels()[i])];
      ChannelStats channel{info.name, info.unit, per_channel[i].all.Finish(), groups.key_names, {}};
      const int slip = objective.info().FindInput(info.slip_input);
      const std::vector<int32_t> sweeps =
          slip < 0 ? std::vector<int32_t>(n_groups, 0)
                   : CountSweeps(groups, objective.data().inputs[static_cast<size_t>(slip)]);
      for (size_t g = 0; g < n_groups; ++g) {
        channel.groups.push_back(
            {groups.keys[g], groups.rows[g], per_channel[i].groups[g].Finish(), sweeps[g]});
      }
      channels->push_back(std::move(channel));
    }
  }
  // R² of the whole objective against each channel's own (weighted) mean.
  ResidualStats stats = total.Finish();
  double total_squares = 0.0;
  for (size_t i = 0; i < k; ++i) {
    const double scale = objective.scales()[i];
    const std::array<double, 3>& spread = per_channel[i].spread;
    total_squares += scale * scale * (spread[2] - spread[1] * spread[1] / spread[0]);
  }
  stats.r2 = total_squares > 0.0 ? 1.0 - stats.chi2 / total_squares
                                 : std::numeric_limits<double>::quiet_NaN();
  return stats;
}

}  // namespace tirefit
