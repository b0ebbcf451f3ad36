#ifndef TIREFIT_TESTS_FUZZ_KEPT_COLUMNS_CHECK_H_
#define TIREFIT_TESTS_FUZZ_KEPT_COLUMNS_CHECK_H_

#include <cstdlib>
#include <string>

#include "tirefit/io/data_file.h"

namespace tirefit {

/// Reads `text` again keeping only some columns (DataFileOptions::columns)
/// and aborts unless the reader refuses it with the same message as the
/// full read (`full_status`, `full`), or keeps exactly those columns of the
/// file with the same values.
inline void CheckKeptColumnsRead(const std::string& text, const std::string& source,
                                 DataFormat format, const Status& full_status,
                                 const Dataset& full) {
  DataFileOptions options;
  options.format = format;
  options.columns = {"fz", "FZ", "SA", "b"};
  Dataset kept;
  const Status status = ParseDataFile(text, source, options, &kept);
  if (status.message() != full_status.message()) std::abort();
  if (!status.ok()) return;
  if (kept.file_column_names() != full.column_names()) std::abort();
  for (int j = 0; j < kept.num_columns(); ++j) {
    const int index = full.FindColumn(kept.column_names()[j]);
    if (index < 0 || kept.column(j) != full.column(index)) std::abort();
    if (kept.unit(j) != full.unit(index)) std::abort();
  }
}

}  // namespace tirefit

#endif  // TIREFIT_TESTS_FUZZ_KEPT_COLUMNS_CHECK_H_
