#ifndef TIREFIT_APPS_RUN_H_
#define TIREFIT_APPS_RUN_H_

#include "console.h"
#include "settings.h"

namespace tirefit::cli {

class DatasetCache;
class WrittenFiles;
struct BatchRow;

/// What one command runs with: its flags' values, where its report and
/// messages go, and, for a row of a batch, the data files the rows share
/// and where the fit's result goes for the batch's summary.
struct Run {
  const Settings& flags;
  Console& console;
  /// Data files read once for every row that uses them; null: each command
  /// reads its own.
  DatasetCache* datasets = nullptr;
  /// Where Publish puts the fit's χ², RMS, iterations, parameters and
  /// warnings (RecordFit); null: not kept.
  BatchRow* row = nullptr;
  /// Where the files written go, unsynced, for the batch to sync them all
  /// once its rows have run; null: each is synced as it is written.
  WrittenFiles* written = nullptr;
};

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_RUN_H_
