#ifndef TIREFIT_SRC_IO_TABLE_READERS_H_
#define TIREFIT_SRC_IO_TABLE_READERS_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/file_text.h"
#include "tirefit/io/csv.h"
#include "tirefit/io/dataset.h"
#include "tirefit/status.h"

namespace tirefit {

/// What a table reader keeps of a file and how it treats its text.
struct TableReading {
  /// The columns to keep (DataFileOptions::columns); empty: every column.
  std::vector<std::string> columns;
  /// As TableLayout::file: the file the text is of, null for text in memory.
  const FileText* file = nullptr;
};

/// ParseCsv with `reading`.
Status ParseCsvTable(std::string_view text, const std::string& source, const CsvOptions& options,
                     const TableReading& reading, Dataset* dataset);

/// ParseTtc with `reading`.
Status ParseTtcTable(std::string_view text, const std::string& source, const TableReading& reading,
                     Dataset* dataset);

}  // namespace tirefit

#endif  // TIREFIT_SRC_IO_TABLE_READERS_H_
