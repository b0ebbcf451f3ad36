#ifndef TIREFIT_REPORT_REPORTER_H_
#define TIREFIT_REPORT_REPORTER_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tirefit/data/tire_data.h"
#include "tirefit/models/model_info.h"
#include "tirefit/solve/fit.h"
#include "tirefit/solve/grid_search.h"
#include "tirefit/solve/seeding.h"
#include "tirefit/status.h"

namespace tirefit {

/// What one run of the pipeline produced: a grid search, a fit, or both (a
/// comparison, the fit started from the grid's best cell), with what was
/// noticed on the way.
struct RunReport {
  const ModelInfo* model = nullptr;
  std::string data_path;
  int64_t rows = 0;
  /// The data's format, axes and units (DescribeReading).
  DataReading reading;
  const GridSearchSummary* grid = nullptr;  ///< May be null.
  const FitSummary* fit = nullptr;          ///< May be null.
  const SeedingSummary* seeding = nullptr;  ///< The candidate starts of a seeded fit; may be null.
  /// Where the model came from (a property file), "" for a built-in one.
  std::string model_source;
  /// One line each: inputs clamped to the model's ranges, inputs the data
  /// lack, and the like.
  std::vector<std::string> notes;
};

/// Whether `report` can be formatted: a model, a grid search or a fit or
/// both, and summaries made for that model (a value per parameter, indices
/// in range). kInvalidInput says what does not match.
Status CheckRunReport(const RunReport& report);

/// The parameters a report lists, in schema order: every used one of a
/// model with few, else the fit's free and unidentifiable ones and the
/// grid's searched ones. The report must pass CheckRunReport.
std::vector<int> ReportedParameters(const RunReport& report);

/// Lines that warn of results that look wrong: a parameter on a bound, a
/// fit that explains almost nothing (R^2 < 0.1), a channel whose measured
/// values are all the same, a grid's best cell on the grid's edge. The
/// report must pass CheckRunReport.
std::vector<std::string> ReportWarnings(const RunReport& report);

/// Turns a RunReport into text. One interface, several formats, in the
/// manner of Google Benchmark's reporters. A report CheckRunReport refuses
/// formats as "".
class Reporter {
 public:
  virtual ~Reporter() = default;
  virtual std::string Format(const RunReport& report) const = 0;
};

/// A human-readable table; with both halves, grid and Ceres side by side;
/// then the channels, the groups, the seeding candidates and the notes.
class ConsoleReporter : public Reporter {
 public:
  std::string Format(const RunReport& report) const override;
};

/// The stable JSON documented in docs/cli.md: with both halves
/// {"model", "data", "grid": {...}, "fit": {...}}; with one, that half's
/// fields at the top level beside "model" and "data".
class JsonReporter : public Reporter {
 public:
  std::string Format(const RunReport& report) const override;
};

/// Numeric columns a spreadsheet reads: "quantity,grid,fit" (only the
/// halves present), one quantity a line, numbers in full precision.
class CsvReporter : public Reporter {
 public:
  std::string Format(const RunReport& report) const override;
};

/// "console", "json" or "csv"; nullptr for anything else.
std::unique_ptr<Reporter> MakeReporter(const std::string& format);

}  // namespace tirefit

#endif  // TIREFIT_REPORT_REPORTER_H_
