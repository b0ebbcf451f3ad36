// libFuzzer target: any bytes into the TTC run-file reader. It must never
// crash, hang or accept a non-finite number; whatever it accepts has one
// unit per channel, is in SAE axes, and survives FormatTtc -> ParseTtc
// unchanged (when FormatTtc can write its names and units); a read keeping
// some columns refuses or accepts it alike. Built and run by tools/fuzz.sh.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kept_columns_check.h"
#include "tirefit/io/ttc_file.h"
#include "tirefit/io/ttc_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tirefit::Dataset dataset;
  const tirefit::Status status = tirefit::ParseTtc(text, "fuzz.dat", &dataset);
  // A reader keeping some columns checks every cell as strictly.
  tirefit::CheckKeptColumnsRead(text, "fuzz.dat", tirefit::DataFormat::kTtc, status, dataset);
  if (!status.ok()) {
    // Every refusal names the source and a line.
    if (status.message().rfind("fuzz.dat:", 0) != 0) std::abort();
    if (status.message().find('\n') != std::string::npos) std::abort();
    return 0;
  }
  if (dataset.num_rows() < 1 || dataset.num_columns() < 1) std::abort();
  if (dataset.axes() != tirefit::Axes::kSae || dataset.first_line() != 4) std::abort();
  for (int j = 0; j < dataset.num_columns(); ++j) {
    if (dataset.unit_origin(j).rfind("fuzz.dat:3:", 0) != 0) std::abort();
    for (double value : dataset.column(j)) {
      if (!std::isfinite(value)) std::abort();
    }
  }
  std::string written;
  if (!tirefit::FormatTtc(dataset, "fuzz", &written).ok()) return 0;  // names with blanks
  tirefit::Dataset again;
  if (!tirefit::ParseTtc(written, "again.dat", &again).ok()) std::abort();
  if (again.column_names() != dataset.column_names()) std::abort();
  for (int j = 0; j < dataset.num_columns(); ++j) {
    if (again.unit(j) != dataset.unit(j) || again.column(j) != dataset.column(j)) std::abort();
  }
  return 0;
}
