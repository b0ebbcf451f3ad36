#include "tirefit/data/row_filter.h"

#include "util/split.h"

namespace tirefit {
namespace {

// Parses one bound; an empty text leaves `value` (the open end) as it is.
Status ParseBound(const std::string& text, const std::string& what, double* value) {
  if (text.empty()) return Status::Ok();
  return ParseDouble(text, what, value);
}

Status ParseRange(const std::string& item, RowRange* range) {
  const size_t colon = item.rfind(':');
  const size_t dots = colon == std::string::npos ? colon : item.find("..", colon + 1);
  if (colon == 0 || dots == std::string::npos || (dots == colon + 1 && dots + 2 == item.size())) {
    return Status::InvalidInput("--where: '" + item +
                                "' is not COLUMN:LO..HI (either bound may be left out, not both)");
  }
  range->column = item.substr(0, colon);
  range->text = item;
  const std::string what = "--where: " + item;
  Status status = ParseBound(item.substr(colon + 1, dots - colon - 1), what + ": lower bound",
                             &range->lo);
  if (status.ok()) status = ParseBound(item.substr(dots + 2), what + ": upper bound", &range->hi);
  if (!status.ok()) return status;
  if (range->lo > range->hi) {
    return Status::InvalidInput(what + ": the lower bound is above the upper one");
  }
  return Status::Ok();
}

}  // namespace

Status ParseRowRanges(const std::string& spec, std::vector<RowRange>* ranges) {
  std::vector<RowRange> parsed;
  for (const std::string& item : SplitList(spec)) {
    RowRange range;
    Status status = ParseRange(item, &range);
    if (!status.ok()) return status;
    parsed.push_back(std::move(range));
  }
  *ranges = std::move(parsed);
  return Status::Ok();
}

Status FilterRows(const std::vector<RowRange>& ranges, Dataset* dataset,
                  RowFilterSummary* summary) {
  std::vector<int> columns;
  for (const RowRange& range : ranges) {
    columns.push_back(dataset->FindColumn(range.column));
    if (columns.back() < 0) {
      return Status::InvalidInput("--where: " + dataset->source() + " has no column '" +
                                  range.column + "' (columns: " + dataset->ColumnList() + ")");
    }
  }
  RowFilterSummary result;
  result.rows_read = dataset->num_rows();
  result.removed.assign(ranges.size(), 0);
  std::vector<int64_t> kept;
  for (int64_t r = 0; r < result.rows_read; ++r) {
    size_t failed = 0;
    for (; failed < ranges.size(); ++failed) {
      const double value = dataset->column(columns[failed])[static_cast<size_t>(r)];
      if (!(ranges[failed].lo <= value && value <= ranges[failed].hi)) break;
    }
    if (failed < ranges.size()) {
      ++result.removed[failed];
    } else {
      kept.push_back(r);
    }
  }
  result.rows_kept = static_cast<int64_t>(kept.size());
  if (result.rows_kept == 0 && result.rows_read > 0) {
    std::string spec;
    for (const RowRange& range : ranges) spec += (spec.empty() ? "" : ",") + range.text;
    return Status::InvalidInput(dataset->source() + ": --where=" + spec + " leaves no row of " +
                                std::to_string(result.rows_read));
  }
  if (result.rows_kept < result.rows_read) dataset->KeepRows(kept);
  *summary = std::move(result);
  return Status::Ok();
}

std::vector<std::string> RowFilterNotes(const std::string& label,
                                        const std::vector<RowRange>& ranges,
                                        const RowFilterSummary& summary) {
  std::vector<std::string> notes;
  if (ranges.empty()) return notes;
  for (size_t i = 0; i < ranges.size(); ++i) {
    notes.push_back(label + " " + ranges[i].text + ": removed " +
                    std::to_string(summary.removed[i]) + " rows");
  }
  notes.push_back(label + ": kept " + std::to_string(summary.rows_kept) + " of " +
                  std::to_string(summary.rows_read) + " rows");
  return notes;
}

}  // namespace tirefit
