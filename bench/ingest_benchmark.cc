// CSV ingestion: MB/s of ReadCsv into columns, and peak memory.

#include <sys/stat.h>

#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fast_float/fast_float.h>

#include "bench_data.h"

namespace tirefit::bench {
namespace {

void ReadCsvFile(benchmark::State& state, const std::string& name) {
  const std::string path = DataPath(name);
  struct stat info;
  if (stat(path.c_str(), &info) != 0) {
    state.SkipWithError(("missing " + path + " (run bench/run.sh)").c_str());
    return;
  }
  const double before = ResetPeakRss();
  int64_t rows = 0;
  for (auto _ : state) {
    Dataset dataset;
    const Status status = ReadCsv(path, &dataset);
    if (!status.ok()) state.SkipWithError(status.message().c_str());
    rows = dataset.num_rows();
    benchmark::DoNotOptimize(dataset);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * info.st_size);
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["file_mb"] = static_cast<double>(info.st_size) / 1e6;
  // The file's text and the columns, at their peak.
  state.counters["peak_rss_mb_added"] = (PeakRssBytes() - before) / 1e6;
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

BENCHMARK_CAPTURE(ReadCsvFile, beckman_1m, "beckman-1m")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FastFloatOnly, beckman_1m, "beckman-1m")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tirefit::bench

BENCHMARK_MAIN();
