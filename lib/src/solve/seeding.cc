#include "tirefit/solve/seeding.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "tirefit/solve/grid_search.h"
#include "util/enum_names.h"
#include "util/parallel.h"

namespace tirefit {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// `params` with every free parameter moved inside its bounds.
std::vector<double> WithinBounds(const Objective& objective, std::vector<double> params) {
  if (!objective.options().use_bounds) return params;
  for (int i : objective.free_parameters()) {
    const ParameterInfo& p = objective.info().parameters[static_cast<size_t>(i)];
    double& value = params[static_cast<size_t>(i)];
    value = std::min(std::max(value, p.lower), p.upper);
  }
  return params;
}

// The objective on a subsample: the same model, channels, scales and free
// set, so that its χ² ranks starts as the full one would.
Status SubsampleObjective(const Objective& objective, const TireData& subsample,
                          std::unique_ptr<Objective>* result) {
  ObjectiveOptions options = objective.options();
  options.channels.clear();
  for (int c : objective.channels()) {
    options.channels.push_back(objective.info().channels[static_cast<size_t>(c)].name);
  }
  options.channel_scales = objective.scales();
  options.channel_weights.clear();  // the scales carry them
  return Objective::Create(objective.model(), subsample, options, result);
}

// The candidate starts: the given one, the model's estimate from the data,
// and the last improvements of a coarse grid around the estimate.
std::vector<SeedCandidate> Candidates(const Objective& subsample, const std::vector<double>& start,
                                      const SeedingOptions& seeding, int num_threads) {
  std::vector<SeedCandidate> candidates;
  candidates.push_back({"start", WithinBounds(subsample, start)});
  std::vector<double> estimate = start;
  if (subsample.model().EstimateStart(subsample, &estimate)) {
    candidates.push_back({"data", WithinBounds(subsample, estimate)});
  }
  GridSearchOptions grid;
  grid.axes = subsample.model().SeedGrid(subsample, candidates.back().start);
  if (grid.axes.empty() || seeding.grid_candidates == 0) return candidates;
  grid.fixed_values = candidates.back().start;
  grid.num_threads = num_threads;
  GridSearchSummary summary;
  if (!GridSearch(subsample, grid, &summary).ok()) return candidates;
  const size_t kept = std::min(summary.trace.size(), static_cast<size_t>(seeding.grid_candidates));
  for (size_t i = 0; i < kept; ++i) {
    const GridImprovement& cell = summary.trace[summary.trace.size() - 1 - i];
    candidates.push_back({"grid " + std::to_string(i + 1), WithinBounds(subsample, cell.parameters)});
  }
  return candidates;
}

// Fits each candidate on the subsample, the candidates spread over the
// threads (each fit is small: one thread serves it best); returns the index
// of the best one, -1 when none could be fitted.
int FitCandidates(const Objective& subsample, const SeedingOptions& seeding,
                  const FitOptions& options, std::vector<SeedCandidate>* candidates,
                  std::vector<std::vector<double>>* fitted) {
  FitOptions local = options;
  local.max_iterations = seeding.candidate_iterations;
  local.compute_standard_errors = false;
  local.num_threads = 1;
  const int64_t n = static_cast<int64_t>(candidates->size());
  fitted->assign(candidates->size(), {});
  // Each thread takes the next candidate left: fits differ in length.
  std::atomic<int64_t> next{0};
  const int threads = ThreadsFor(options.num_threads, n, 1);
  ParallelFor(threads, threads, [&](int, int64_t, int64_t) {
    for (int64_t i = next++; i < n; i = next++) {
      SeedCandidate& candidate = (*candidates)[static_cast<size_t>(i)];
      std::vector<double>& result = (*fitted)[static_cast<size_t>(i)];
      candidate.start_chi2 = subsample.ChiSquare(candidate.start.data());
      FitSummary summary;
      if (!std::isfinite(candidate.start_chi2) || !Fit(subsample, candidate.start, local, &summary).ok()) {
        candidate.chi2 = std::numeric_limits<double>::infinity();
        result = candidate.start;
        continue;
      }
      candidate.chi2 = summary.weighting.robust_cost;  // what the fit minimised
      candidate.iterations = summary.iterations;
      candidate.converged = summary.converged;
      result = summary.parameters;
    }
  });
  int winner = -1;
  for (size_t i = 0; i < candidates->size(); ++i) {
    const double chi2 = (*candidates)[i].chi2;
    if (std::isfinite(chi2) && (winner < 0 || chi2 < (*candidates)[static_cast<size_t>(winner)].chi2)) {
      winner = static_cast<int>(i);
    }
  }
  return winner;
}

}  // namespace

const char* SeedingToString(Seeding seeding) {
  return seeding == Seeding::kDefault ? "default" : "none";
}

bool StringToSeeding(const std::string& text, Seeding* seeding) {
  return EnumFromName(text, {Seeding::kDefault, Seeding::kNone}, SeedingToString, seeding);
}

bool SeedingOptions::IsValid(std::string* error) const {
  if (subsample_rows < 1 || grid_candidates < 0 || candidate_iterations < 1) {
    *error = "seeding: subsample_rows and candidate_iterations must be >= 1, grid_candidates >= 0";
    return false;
  }
  return true;
}

Status FitWithSeeding(const Objective& objective, const std::vector<double>& start_values,
                      const SeedingOptions& seeding, const FitOptions& options,
                      SeedingSummary* seeding_summary, FitSummary* summary) {
  std::string error;
  if (!seeding.IsValid(&error)) return Status::InvalidInput(error);
  const Clock::time_point clock_start = Clock::now();
  *seeding_summary = SeedingSummary();
  seeding_summary->seeding = seeding.seeding;
  const std::vector<double> start =
      start_values.empty() ? objective.info().DefaultValues() : start_values;
  Status status = CheckFitStart(objective, start);
  if (!status.ok()) return status;
  if (seeding.seeding == Seeding::kNone) return Fit(objective, start, options, summary);

  const TireData subsample_data = SubsampleRows(objective.data(), seeding.subsample_rows);
  std::unique_ptr<Objective> subsample;
  status = SubsampleObjective(objective, subsample_data, &subsample);
  if (!status.ok()) return status;
  seeding_summary->subsample_rows = subsample->num_rows();
  seeding_summary->candidates = Candidates(*subsample, start, seeding, options.num_threads);
  std::vector<std::vector<double>> fitted;
  seeding_summary->winner =
      FitCandidates(*subsample, seeding, options, &seeding_summary->candidates, &fitted);
  seeding_summary->seconds = SecondsSince(clock_start);
  const std::vector<double>& best =
      seeding_summary->winner >= 0 ? fitted[static_cast<size_t>(seeding_summary->winner)] : start;
  status = Fit(objective, best, options, summary);
  if (!status.ok()) return status;
  summary->seconds = SecondsSince(clock_start);
  return Status::Ok();
}

}  // namespace tirefit
