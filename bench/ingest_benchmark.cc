// Ingestion: MB/s of ReadCsv into columns and of ReadDataFile keeping the
// columns a fit reads of a TTC file, with minor page faults and peak memory.
// Rates are of wall time (the readers run on every core).

#include <sys/resource.h>
#include <sys/stat.h>

#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fast_float/fast_float.h>

#include "bench_data.h"

namespace tirefit::bench {
namespace {

int64_t MinorFaults() {
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Times `read(path, &dataset)` on the file `path`.
template <typename Read>
void ReadFile(benchmark::State& state, const std::string& path, const Read& read) {
  struct stat info;
  if (stat(path.c_str(), &info) != 0) {
    state.SkipWithError(("missing " + path + " (run bench/run.sh)").c_str());
    return;
  }
  const double before = ResetPeakRss();
  const int64_t faults = MinorFaults();
  int64_t rows = 0;
  int columns = 0;
  for (auto _ : state) {
    Dataset dataset;
    const Status status = read(path, &dataset);
    if (!status.ok()) state.SkipWithError(status.message().c_str());
    rows = dataset.num_rows();
    columns = dataset.num_columns();
    benchmark::DoNotOptimize(dataset);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * info.st_size);
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["columns_kept"] = columns;
  state.counters["file_mb"] = static_cast<double>(info.st_size) / 1e6;
  state.counters["minor_faults"] = static_cast<double>(MinorFaults() - faults) /
                                   static_cast<double>(state.iterations());
  // The columns and the text not yet let go, at their peak.
  state.counters["peak_rss_mb_added"] = (PeakRssBytes() - before) / 1e6;
}

void ReadCsvFile(benchmark::State& state, const std::string& name) {
  ReadFile(state, DataPath(name),
           [](const std::string& path, Dataset* dataset) { return ReadCsv(path, dataset); });
}

// A 1 M-row TTC file of 21 channels, of which a Magic Trick fit on SA, FZ
// and FY keeps three (bench/peers/make_ttc.py writes it).
void ReadTtcColumns(benchmark::State& state, const std::string& name) {
  DataFileOptions options;
  options.columns = {"SA", "FZ", "FY"};
  const char* dir = std::getenv("TIREFIT_BENCH_DATA");
  ReadFile(state, std::string(dir != nullptr ? dir : "bench-data") + "/" + name + ".dat",
           [&options](const std::string& path, Dataset* dataset) {
             return ReadDataFile(path, options, dataset);
           });
}

// The ceiling for ReadCsv: fast_float alone on the file's numbers, their
// cells found beforehand (no checks, no columns, one thread).
void FastFloatOnly(benchmark::State& state, const std::string& name) {
  std::string text;
  if (!ReadFileToString(DataPath(name), &text).ok()) {
    state.SkipWithError("missing data (run bench/run.sh)");
    return;
  }
  std::vector<std::pair<size_t, size_t>> cells;
  size_t begin = text.find('\n') + 1;
  for (size_t i = begin; i < text.size(); ++i) {
    if (text[i] == ',' || text[i] == '\n') {
      cells.emplace_back(begin, i);
      begin = i + 1;
    }
  }
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& [first, last] : cells) {
      double value = 0.0;
      fast_float::from_chars(text.data() + first, text.data() + last, value);
      sum += value;
    }
    benchmark::DoNotOptimize(&sum);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["ns_per_number"] = benchmark::Counter(
      static_cast<double>(cells.size()), benchmark::Counter::kIsIterationInvariantRate |
                                             benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(ReadCsvFile, beckman_1m, "beckman-1m")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(ReadTtcColumns, rig_1m, "rig-1m")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FastFloatOnly, beckman_1m, "beckman-1m")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tirefit::bench

BENCHMARK_MAIN();
