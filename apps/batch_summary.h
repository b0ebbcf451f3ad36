#ifndef TIREFIT_APPS_BATCH_SUMMARY_H_
#define TIREFIT_APPS_BATCH_SUMMARY_H_

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "text_table.h"
#include "tirefit/report/reporter.h"
#include "tirefit/status.h"

namespace tirefit::cli {

/// One row of a batch's summary: how the fit of one manifest row went.
struct BatchRow {
  std::string id;
  /// "ok", "failed" (the fit failed or did not converge) or "input-error"
  /// (StatusOfExitCode).
  std::string status;
  int exit_code = 0;
  /// The fit's χ², RMS and Ceres iterations; NaN and -1 when no fit ran.
  double chi2 = std::numeric_limits<double>::quiet_NaN();
  double rms = std::numeric_limits<double>::quiet_NaN();
  int iterations = -1;
  double seconds = 0.0;  ///< The row's wall time, reading to writing.
  /// Why it failed, and the report's warnings, "; "-separated.
  std::string message;
  /// The fitted parameters {name: value}, as the fit's JSON gives them
  /// (the JSON summary only).
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
};

/// "ok" (0), "failed" (1) or "input-error" (2).
std::string StatusOfExitCode(int exit_code);

/// The χ², RMS, iterations, seconds, parameters and warnings of a fit's
/// JSON report (what `tirefit fit --json` writes) into `row`, and whether
/// the fit converged; kInvalidInput naming `source` when the text is not
/// such a report.
Status ReadFitReport(const std::string& json, const std::string& source, BatchRow* row,
                     bool* converged);

/// The χ², RMS, iterations, parameters and warnings of the fit of
/// `report` (which has one) into `row`, as ReadFitReport reads them from
/// the report's JSON.
void RecordFit(const RunReport& report, BatchRow* row);

/// The summary as CSV: id,status,exit_code,chi2,rms,iterations,seconds,message;
/// numbers in the shortest form that reads back exactly, empty where absent.
std::string FormatSummaryCsv(const std::vector<BatchRow>& rows);

/// The summary as JSON: {"rows": [{id, status, ..., params}], "exit_code"}.
std::string FormatSummaryJson(const std::vector<BatchRow>& rows);

/// An aligned table for the terminal, and a count of each status.
std::string FormatSummaryTable(const std::vector<BatchRow>& rows);

/// The rows of a summary FormatSummaryCsv or FormatSummaryJson wrote
/// (`text`, from `source`), for --merge.
Status ParseSummary(const std::string& text, const std::string& source,
                    std::vector<BatchRow>* rows);

/// The worst exit code of `rows` (0 for none).
int WorstExitCode(const std::vector<BatchRow>& rows);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_BATCH_SUMMARY_H_
