#ifndef TIREFIT_BENCH_BENCH_DATA_H_
#define TIREFIT_BENCH_BENCH_DATA_H_

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "tirefit/tirefit.h"

namespace tirefit::bench {

/// The CSV files bench/run.sh writes: $TIREFIT_BENCH_DATA/<name>.csv
/// (beckman-336: the bundled data; beckman-1m: Beckman's 21 slips x 60 000
/// loads = 1.26 M rows).
inline std::string DataPath(const std::string& name) {
  const char* dir = std::getenv("TIREFIT_BENCH_DATA");
  return std::string(dir != nullptr ? dir : "bench-data") + "/" + name + ".csv";
}

inline FitData LoadOrDie(const std::string& name, const std::string& model = "magic-trick") {
  Dataset dataset;
  Status status = ReadCsv(DataPath(name), &dataset);
  FitData data;
  if (status.ok()) status = MakeFitData(dataset, FindModel(model)->info(), {}, &data);
  if (!status.ok()) {
    std::fprintf(stderr, "%s (run bench/run.sh, which makes the data)\n", status.message().c_str());
    std::exit(2);
  }
  return data;
}

/// Peak resident set size of this process so far, in bytes.
inline double PeakRssBytes() {
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

}  // namespace tirefit::bench

#endif  // TIREFIT_BENCH_BENCH_DATA_H_
