// Ceres fits of the Magic Trick, end to end inside the library (problem
// set-up included), from Beckman's grid seed.

#include <benchmark/benchmark.h>

#include "bench_data.h"

namespace tirefit::bench {
namespace {

void RunFit(benchmark::State& state, const std::string& data_name, Derivatives derivatives,
            LinearSolver solver) {
  const TireData data = LoadOrDie(data_name);  // the CSV text is freed again
  const double rss_with_data = ResetPeakRss();
  const Model& model = *FindModel("magic-trick");
  ObjectiveOptions objective_options;
  objective_options.residuals.derivatives = derivatives;
  objective_options.residuals.rows_per_block = static_cast<int>(state.range(0));
  const std::unique_ptr<Objective> objective = ObjectiveOrDie(model, data, objective_options);
  FitOptions options;
  options.linear_solver = solver;
  const std::vector<double> start = {9.625, 31.0, 2.375};
  FitSummary summary;
  for (auto _ : state) {
    const Status status = Fit(*objective, start, options, &summary);
    if (!status.ok() || !summary.converged) state.SkipWithError("fit failed");
    benchmark::DoNotOptimize(summary.parameters.data());
  }
  const double rows = static_cast<double>(data.num_rows());
  state.counters["rows"] = rows;
  state.counters["iterations"] = summary.iterations;
  state.counters["A"] = summary.parameters[0];
  state.counters["B"] = summary.parameters[1];
  state.counters["P"] = summary.parameters[2];
  state.counters["chi2"] = summary.chi2;
  // Memory the objective and the fits add at their peak on top of the loaded
  // data, plus the data's own 24 bytes per row (slip, load, force columns),
  // per point.
  state.counters["peak_bytes_per_point"] = (PeakRssBytes() - rss_with_data) / rows + 24.0;
}

// What `tirefit fit --data=FILE` runs with its defaults: from the model's
// default start, seeded (FitWithSeeding), dense QR. The warm counterpart
// of the time the CLI reports (bench/run.sh runs the CLI once per process).
void RunSeededFit(benchmark::State& state, const std::string& data_name) {
  const TireData data = LoadOrDie(data_name);
  const Model& model = *FindModel("magic-trick");
  const std::unique_ptr<Objective> objective = ObjectiveOrDie(model, data);
  FitSummary summary;
  SeedingSummary seeding;
  for (auto _ : state) {
    const Status status =
        FitWithSeeding(*objective, model.info().DefaultValues(), SeedingOptions(), FitOptions(),
                       &seeding, &summary);
    if (!status.ok() || !summary.converged) state.SkipWithError("fit failed");
    benchmark::DoNotOptimize(summary.parameters.data());
  }
  state.counters["rows"] = static_cast<double>(data.num_rows());
  state.counters["iterations"] = summary.iterations;
  state.counters["A"] = summary.parameters[0];
  state.counters["B"] = summary.parameters[1];
  state.counters["P"] = summary.parameters[2];
  state.counters["chi2"] = summary.chi2;
}

void Args(benchmark::internal::Benchmark* b) { b->Arg(4096)->Unit(benchmark::kMillisecond); }

BENCHMARK_CAPTURE(RunFit, small_336_analytic, "beckman-336", Derivatives::kAnalytic, LinearSolver::kDenseQr)->Apply(Args);
BENCHMARK_CAPTURE(RunFit, small_336_autodiff, "beckman-336", Derivatives::kAutomatic, LinearSolver::kDenseQr)->Apply(Args);
BENCHMARK_CAPTURE(RunFit, large_1m_analytic_cholesky, "beckman-1m", Derivatives::kAnalytic, LinearSolver::kDenseNormalCholesky)->Apply(Args);
BENCHMARK_CAPTURE(RunFit, large_1m_analytic_qr, "beckman-1m", Derivatives::kAnalytic, LinearSolver::kDenseQr)->Apply(Args);
BENCHMARK_CAPTURE(RunFit, large_1m_autodiff_cholesky, "beckman-1m", Derivatives::kAutomatic, LinearSolver::kDenseNormalCholesky)->Apply(Args);
BENCHMARK_CAPTURE(RunSeededFit, large_1m_cli_defaults, "beckman-1m")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tirefit::bench

BENCHMARK_MAIN();
