// libFuzzer target: any bytes, as a file, into the MATLAB .mat reader
// (ReadMat reads a path, so each input is written to a file first). It must
// never crash, hang or allocate without bound (libFuzzer's -rss_limit_mb),
// inside tirefit or matio; whatever it refuses is refused in one line
// naming the file; whatever it accepts has rows, channels of one length
// and the MAT format, and a read keeping some columns gives those columns'
// values alike. Built and run by tools/fuzz.sh.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tirefit/io/mat_file.h"

namespace {

// This process's input file (libFuzzer runs inputs one at a time).
const std::string& InputPath() {
  static const std::string path = "/tmp/tirefit_mat_fuzzer_" + std::to_string(getpid()) + ".mat";
  return path;
}

bool WriteInput(const uint8_t* data, size_t size) {
  std::FILE* file = std::fopen(InputPath().c_str(), "wb");
  if (file == nullptr) return false;
  const bool written = std::fwrite(data, 1, size, file) == size;
  return std::fclose(file) == 0 && written;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!WriteInput(data, size)) std::abort();
  const std::string& path = InputPath();
  tirefit::Dataset dataset;
  const tirefit::Status status = tirefit::ReadMat(path, {}, &dataset);
  if (!status.ok()) {
    if (status.code() != tirefit::StatusCode::kInvalidInput) std::abort();
    if (status.message().rfind(path + ": ", 0) != 0) std::abort();
    if (status.message().find('\n') != std::string::npos) std::abort();
    return 0;
  }
  if (dataset.num_rows() < 1 || dataset.num_columns() < 1 || dataset.format() != "MAT") std::abort();
  for (int j = 0; j < dataset.num_columns(); ++j) {
    if (static_cast<int64_t>(dataset.column(j).size()) != dataset.num_rows()) std::abort();
  }
  // Keeping the first channel reads it alike.
  const std::string& first = dataset.column_names()[0];
  tirefit::Dataset kept;
  if (!tirefit::ReadMat(path, {first}, &kept).ok()) std::abort();
  if (kept.num_columns() != 1 || kept.column_names()[0] != first) std::abort();
  // Bit for bit: a channel may hold NaN, which == never matches.
  const std::vector<double>& all = dataset.column(0);
  const std::vector<double>& one = kept.column(0);
  if (one.size() != all.size() || std::memcmp(one.data(), all.data(), all.size() * sizeof(double)) != 0 ||
      kept.unit(0) != dataset.unit(0)) {
    std::abort();
  }
  return 0;
}
