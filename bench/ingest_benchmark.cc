// CSV ingestion: MB/s of ReadCsv into columns, and peak memory.

#include <sys/stat.h>

#include <benchmark/benchmark.h>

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

BENCHMARK_CAPTURE(ReadCsvFile, beckman_1m, "beckman-1m")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tirefit::bench

BENCHMARK_MAIN();
