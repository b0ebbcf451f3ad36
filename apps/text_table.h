#ifndef TIREFIT_APPS_TEXT_TABLE_H_
#define TIREFIT_APPS_TEXT_TABLE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tirefit/status.h"

namespace tirefit::cli {

/// A CSV of text cells with a header line: a batch's manifest, or the
/// summary of a shard. RFC 4180 quoting: a cell may be quoted, a quoted cell
/// may hold the delimiter, a line break and "" for a quote (CsvCell writes
/// such cells). Lines starting with '#' and blank lines are skipped; a CR
/// before a line's LF is dropped.
struct TextTable {
  struct Row {
    int64_t line = 0;  ///< The file's line the row starts on (1-based).
    std::vector<std::string> cells;
  };
  std::string source;  ///< The file, for messages.
  std::vector<std::string> columns;
  std::vector<Row> rows;

  /// The index of `column`, -1 if absent.
  int Find(const std::string& column) const;
};

/// Parses `text` from `source`. A header with an empty or repeated column,
/// a row whose number of cells is not the header's, an unterminated quote
/// or text after a closing quote: kInvalidInput "SOURCE:LINE[:COL]: ...";
/// no header line: "SOURCE: ...".
Status ParseTextTable(const std::string& text, const std::string& source, TextTable* table);

/// ParseTextTable of the file `path`; a file that cannot be read: kIoError.
Status ReadTextTable(const std::string& path, TextTable* table);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_TEXT_TABLE_H_
