// libFuzzer target: any bytes into the CSV reader. It must never crash,
// hang or accept a non-finite number, and whatever it accepts must survive
// FormatCsv -> ParseCsv unchanged; a read keeping some columns refuses or
// accepts it alike. Built and run by tools/fuzz.sh.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kept_columns_check.h"
#include "tirefit/io/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tirefit::Dataset dataset;
  const tirefit::Status status = tirefit::ParseCsv(text, "fuzz.csv", &dataset);
  // A reader keeping some columns checks every cell as strictly.
  tirefit::CheckKeptColumnsRead(text, "fuzz.csv", tirefit::DataFormat::kCsv, status, dataset);
  if (!status.ok()) {
    // Every refusal names the source and a line.
    if (status.message().rfind("fuzz.csv:", 0) != 0) std::abort();
    return 0;
  }
  if (dataset.num_rows() < 1 || dataset.num_columns() < 1) std::abort();
  for (int j = 0; j < dataset.num_columns(); ++j) {
    for (double value : dataset.column(j)) {
      if (!std::isfinite(value)) std::abort();
    }
  }
  tirefit::Dataset again;
  if (!tirefit::ParseCsv(tirefit::FormatCsv(dataset), "again.csv", &again).ok()) std::abort();
  if (again.column_names() != dataset.column_names()) std::abort();
  for (int j = 0; j < dataset.num_columns(); ++j) {
    if (again.column(j) != dataset.column(j)) std::abort();
  }
  return 0;
}
