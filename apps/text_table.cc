#include "text_table.h"

#include <set>

#include "tirefit/io/file_io.h"

namespace tirefit::cli {
namespace {

// Splits the text into records of cells. A hand-written reader: Debian's
// C++ CSV library (libfccp-dev) fixes the number of columns at compile time,
// and a manifest's columns are whatever flags its author chose.
class Splitter {
 public:
  Splitter(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  // The next record into `cells` (false at the end), skipping comment and
  // blank lines; `line` is where it starts.
  Status Next(std::vector<std::string>* cells, int64_t* line, bool* found) {
    *found = false;
    while (at_ < text_.size() && (text_[at_] == '#' || LineIsBlank())) SkipLine();
    if (at_ >= text_.size()) return Status::Ok();
    *found = true;
    *line = line_;
    cells->assign(1, std::string());
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\n' || (c == '\r' && at_ + 1 < text_.size() && text_[at_ + 1] == '\n')) {
        SkipLine();
        return Status::Ok();
      }
      if (c == ',') {
        cells->emplace_back();
        ++at_;
      } else if (c == '"' && cells->back().empty() && !after_quote_) {
        Status status = Quoted(&cells->back());
        if (!status.ok()) return status;
      } else if (after_quote_) {
        return Error("text after a closing quote");
      } else {
        cells->back() += c;
        ++at_;
      }
      if (c == ',') after_quote_ = false;
    }
    after_quote_ = false;
    return Status::Ok();
  }

 private:
  bool LineIsBlank() const {
    size_t i = at_;
    while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\r')) ++i;
    return i >= text_.size() || text_[i] == '\n';
  }

  void SkipLine() {
    const size_t end = text_.find('\n', at_);
    at_ = end == std::string::npos ? text_.size() : end + 1;
    ++line_;
    line_start_ = at_;
    after_quote_ = false;
  }

  Status Quoted(std::string* cell) {
    const int64_t line = line_;
    const size_t column = at_ - line_start_ + 1;
    for (++at_; at_ < text_.size(); ++at_) {
      const char c = text_[at_];
      if (c == '"' && at_ + 1 < text_.size() && text_[at_ + 1] == '"') {
        *cell += '"';
        ++at_;
      } else if (c == '"') {
        ++at_;
        after_quote_ = true;
        return Status::Ok();
      } else {
        if (c == '\n') {
          ++line_;
          line_start_ = at_ + 1;
        }
        *cell += c;
      }
    }
    return Status::InvalidInput(source_ + ":" + std::to_string(line) + ":" +
                                std::to_string(column) + ": a quote that is never closed");
  }

  Status Error(const std::string& what) const {
    return Status::InvalidInput(source_ + ":" + std::to_string(line_) + ":" +
                                std::to_string(at_ - line_start_ + 1) + ": " + what);
  }

  const std::string& text_;
  const std::string& source_;
  size_t at_ = 0;
  size_t line_start_ = 0;
  int64_t line_ = 1;
  bool after_quote_ = false;
};

Status CheckHeader(const TextTable& table, int64_t line) {
  std::set<std::string> seen;
  for (size_t j = 0; j < table.columns.size(); ++j) {
    const std::string where = table.source + ":" + std::to_string(line) + ": column " +
                              std::to_string(j + 1) + ": ";
    if (table.columns[j].empty()) return Status::InvalidInput(where + "has no name");
    if (!seen.insert(table.columns[j]).second) {
      return Status::InvalidInput(where + "'" + table.columns[j] + "' is named twice");
    }
  }
  return Status::Ok();
}

}  // namespace

int TextTable::Find(const std::string& column) const {
  for (size_t j = 0; j < columns.size(); ++j) {
    if (columns[j] == column) return static_cast<int>(j);
  }
  return -1;
}

Status ParseTextTable(const std::string& text, const std::string& source, TextTable* table) {
  *table = TextTable();
  table->source = source;
  Splitter splitter(text, source);
  int64_t line = 0;
  bool found = false;
  Status status = splitter.Next(&table->columns, &line, &found);
  if (!status.ok()) return status;
  if (!found) return Status::InvalidInput(source + ": no header line (the file is empty)");
  status = CheckHeader(*table, line);
  while (status.ok()) {
    TextTable::Row row;
    status = splitter.Next(&row.cells, &row.line, &found);
    if (!status.ok() || !found) break;
    if (row.cells.size() != table->columns.size()) {
      return Status::InvalidInput(source + ":" + std::to_string(row.line) + ": " +
                                  std::to_string(row.cells.size()) + " cells where the header has " +
                                  std::to_string(table->columns.size()));
    }
    table->rows.push_back(std::move(row));
  }
  return status;
}

Status ReadTextTable(const std::string& path, TextTable* table) {
  std::string text;
  Status status = ReadFileToString(path, &text);
  if (!status.ok()) return status;
  return ParseTextTable(text, path, table);
}

}  // namespace tirefit::cli
