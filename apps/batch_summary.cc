#include "batch_summary.h"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "tirefit/io/csv.h"

namespace tirefit::cli {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kColumns[] = {"id",         "status",  "exit_code", "chi2",
                                    "rms",        "iterations", "seconds", "message"};

// A number as JSON writes it (the shortest text that reads back to the same
// double), "" when not finite.
std::string Number(double value) { return std::isfinite(value) ? Json(value).dump() : ""; }

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

double ToDouble(const Json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

void AddMessage(const std::string& message, BatchRow* row) {
  row->message += (row->message.empty() ? "" : "; ") + message;
}

// A summary cell as a number: "" is absent (NaN); anything else must read
// whole.
Status CellNumber(const std::string& cell, const std::string& where, double* value) {
  *value = std::numeric_limits<double>::quiet_NaN();
  if (cell.empty()) return Status::Ok();
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || errno == ERANGE) {
    return Status::InvalidInput(where + ": '" + cell + "' is not a number");
  }
  return Status::Ok();
}

Status RowFromCells(const TextTable::Row& cells, const std::string& source, BatchRow* row) {
  const std::string where = source + ":" + std::to_string(cells.line);
  row->id = cells.cells[0];
  row->status = cells.cells[1];
  row->message = cells.cells[7];
  double exit_code = 0.0, iterations = 0.0;
  Status status = CellNumber(cells.cells[2], where + ": exit_code", &exit_code);
  if (status.ok()) status = CellNumber(cells.cells[3], where + ": chi2", &row->chi2);
  if (status.ok()) status = CellNumber(cells.cells[4], where + ": rms", &row->rms);
  if (status.ok()) status = CellNumber(cells.cells[5], where + ": iterations", &iterations);
  if (status.ok()) status = CellNumber(cells.cells[6], where + ": seconds", &row->seconds);
  if (!status.ok()) return status;
  row->exit_code = static_cast<int>(exit_code);
  row->iterations = std::isnan(iterations) ? -1 : static_cast<int>(iterations);
  if (!(exit_code >= 0 && exit_code <= 2) || StatusOfExitCode(row->exit_code) != row->status) {
    return Status::InvalidInput(where + ": status '" + row->status + "' and exit_code '" +
                                cells.cells[2] + "' do not agree");
  }
  return Status::Ok();
}

Status ParseSummaryCsv(const std::string& text, const std::string& source,
                       std::vector<BatchRow>* rows) {
  TextTable table;
  Status status = ParseTextTable(text, source, &table);
  if (!status.ok()) return status;
  const std::vector<std::string> expected(std::begin(kColumns), std::end(kColumns));
  if (table.columns != expected) {
    return Status::InvalidInput(source + ": not a batch summary (its header is not "
                                "id,status,exit_code,chi2,rms,iterations,seconds,message)");
  }
  for (const TextTable::Row& cells : table.rows) {
    BatchRow row;
    status = RowFromCells(cells, source, &row);
    if (!status.ok()) return status;
    rows->push_back(std::move(row));
  }
  return Status::Ok();
}

Status ParseSummaryJson(const std::string& text, const std::string& source,
                        std::vector<BatchRow>* rows) {
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object() || !json.contains("rows") ||
      !json["rows"].is_array()) {
    return Status::InvalidInput(source + ": not a batch summary (no \"rows\" array)");
  }
  for (const Json& item : json["rows"]) {
    if (!item.is_object() || !item.value("id", Json()).is_string() ||
        !item.value("status", Json()).is_string() || !item.value("exit_code", Json()).is_number_integer()) {
      return Status::InvalidInput(source + ": a row without id, status and exit_code");
    }
    BatchRow row;
    row.id = item["id"].get<std::string>();
    row.status = item["status"].get<std::string>();
    row.exit_code = item["exit_code"].get<int>();
    row.chi2 = ToDouble(item.value("chi2", Json()));
    row.rms = ToDouble(item.value("rms", Json()));
    const Json iterations = item.value("iterations", Json());
    row.iterations = iterations.is_number_integer() ? iterations.get<int>() : -1;
    row.seconds = ToDouble(item.value("seconds", Json()));
    const Json message = item.value("message", Json());
    row.message = message.is_string() ? message.get<std::string>() : "";
    row.params = item.value("params", Json::object());
    if (StatusOfExitCode(row.exit_code) != row.status) {
      return Status::InvalidInput(source + ": row '" + row.id + "': status and exit_code do not agree");
    }
    rows->push_back(std::move(row));
  }
  return Status::Ok();
}

}  // namespace

std::string StatusOfExitCode(int exit_code) {
  return exit_code == 0 ? "ok" : exit_code == 1 ? "failed" : "input-error";
}

Status ReadFitReport(const std::string& text, const std::string& source, BatchRow* row,
                     bool* converged) {
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object() || !json.contains("params") ||
      !json["params"].is_object() || !json.value("iterations", Json()).is_number_integer() ||
      !json.value("converged", Json()).is_boolean()) {
    return Status::InvalidInput(source + ": not the JSON report of a fit");
  }
  row->params = json["params"];
  row->chi2 = ToDouble(json.value("chi2", Json()));
  row->rms = ToDouble(json.value("rms", Json()));
  row->iterations = json["iterations"].get<int>();
  row->seconds = ToDouble(json.value("seconds", Json()));
  *converged = json["converged"].get<bool>();
  for (const Json& warning : json.value("warnings", Json::array())) {
    if (warning.is_string()) AddMessage("warning: " + warning.get<std::string>(), row);
  }
  return Status::Ok();
}

void RecordFit(const RunReport& report, BatchRow* row) {
  const FitSummary& fit = *report.fit;
  row->chi2 = fit.stats.chi2;
  row->rms = fit.stats.rms;
  row->iterations = fit.iterations;
  row->params = Json::object();
  for (int i : ReportedParameters(report)) {
    row->params[report.model->parameters[static_cast<size_t>(i)].name] =
        fit.parameters[static_cast<size_t>(i)];
  }
  for (const std::string& warning : ReportWarnings(report)) AddMessage("warning: " + warning, row);
}

std::string FormatSummaryCsv(const std::vector<BatchRow>& rows) {
  std::string text;
  for (const char* column : kColumns) text += std::string(text.empty() ? "" : ",") + column;
  text += "\n";
  for (const BatchRow& row : rows) {
    text += (row.id.empty() ? "" : CsvCell(row.id)) + "," + row.status + "," + std::to_string(row.exit_code) + "," +
            Number(row.chi2) + "," + Number(row.rms) + "," +
            (row.iterations < 0 ? "" : std::to_string(row.iterations)) + "," +
            Number(row.seconds) + "," + (row.message.empty() ? "" : CsvCell(row.message)) + "\n";
  }
  return text;
}

std::string FormatSummaryJson(const std::vector<BatchRow>& rows) {
  Json list = Json::array();
  for (const BatchRow& row : rows) {
    list.push_back({{"id", row.id},
                    {"status", row.status},
                    {"exit_code", row.exit_code},
                    {"chi2", NumberOrNull(row.chi2)},
                    {"rms", NumberOrNull(row.rms)},
                    {"iterations", row.iterations < 0 ? Json(nullptr) : Json(row.iterations)},
                    {"seconds", NumberOrNull(row.seconds)},
                    {"message", row.message},
                    {"params", row.params}});
  }
  const Json json = {{"rows", list}, {"exit_code", WorstExitCode(rows)}};
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string FormatSummaryTable(const std::vector<BatchRow>& rows) {
  size_t id_width = 2;
  for (const BatchRow& row : rows) id_width = std::max(id_width, row.id.size());
  std::string text;
  // One line: each cell padded to its column (left or right aligned), the
  // line's trailing blanks dropped.
  auto cell = [&text](std::string_view value, size_t width, bool left) {
    const size_t pad = width > value.size() ? width - value.size() : 0;
    if (!left) text.append(pad, ' ');
    text += value;
    if (left) text.append(pad, ' ');
    text += "  ";
  };
  auto line = [&](std::string_view id, std::string_view status, std::string_view chi2,
                  std::string_view rms, std::string_view iterations, std::string_view seconds,
                  std::string_view message) {
    cell(id, id_width, true);
    cell(status, 11, true);
    cell(chi2, 14, false);
    cell(rms, 12, false);
    cell(iterations, 5, false);
    cell(seconds, 8, false);
    text += message;
    while (!text.empty() && text.back() == ' ') text.pop_back();
    text += '\n';
  };
  // As printf's %.{precision}g or %.{precision}f would print it; "-" when
  // not finite.
  auto number = [](double value, std::chars_format format, int precision) {
    char digits[64];
    const std::to_chars_result end =
        std::to_chars(digits, digits + sizeof(digits), value, format, precision);
    return std::isfinite(value) ? std::string(digits, end.ptr) : std::string("-");
  };
  line("id", "status", "chi2", "rms", "iter", "seconds", "message");
  int counts[3] = {0, 0, 0};
  for (const BatchRow& row : rows) {
    ++counts[std::clamp(row.exit_code, 0, 2)];
    line(row.id, row.status, number(row.chi2, std::chars_format::general, 6),
         number(row.rms, std::chars_format::general, 6),
         row.iterations < 0 ? "-" : std::to_string(row.iterations),
         number(row.seconds, std::chars_format::fixed, 3), row.message);
  }
  text += std::to_string(rows.size()) + (rows.size() == 1 ? " fit: " : " fits: ") +
          std::to_string(counts[0]) + " ok, " + std::to_string(counts[1]) + " failed, " +
          std::to_string(counts[2]) + (counts[2] == 1 ? " input error\n" : " input errors\n");
  return text;
}

Status ParseSummary(const std::string& text, const std::string& source,
                    std::vector<BatchRow>* rows) {
  const bool json = source.size() >= 5 && source.compare(source.size() - 5, 5, ".json") == 0;
  return json ? ParseSummaryJson(text, source, rows) : ParseSummaryCsv(text, source, rows);
}

int WorstExitCode(const std::vector<BatchRow>& rows) {
  int worst = 0;
  for (const BatchRow& row : rows) worst = std::max(worst, row.exit_code);
  return worst;
}

}  // namespace tirefit::cli
