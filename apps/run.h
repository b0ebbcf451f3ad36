#ifndef TIREFIT_APPS_RUN_H_
#define TIREFIT_APPS_RUN_H_

#include <string>

#include "console.h"
#include "settings.h"

namespace tirefit::cli {

class DatasetCache;

/// What one command runs with: its flags' values, where its report and
/// messages go, and, for a row of a batch, the data files the rows share
/// and where the report's JSON is kept for the batch's summary.
struct Run {
  const Settings& flags;
  Console& console;
  /// Data files read once for every row that uses them; null: each command
  /// reads its own.
  DatasetCache* datasets = nullptr;
  /// Set by Publish to the JSON report of the run (what --json writes);
  /// null: not kept.
  std::string* report_json = nullptr;
};

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_RUN_H_
