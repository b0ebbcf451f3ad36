#ifndef TIREFIT_APPS_PIPELINE_H_
#define TIREFIT_APPS_PIPELINE_H_

#include <string>

#include "tirefit/tirefit.h"

namespace tirefit::cli {

/// The data and model a subcommand works on, from --data, --model and
/// --columns.
struct Inputs {
  const Model* model = nullptr;
  std::string data_path;
  FitData data;
};

/// The model named by --model, or `default_model` when the flag is empty.
Status ResolveModel(const std::string& default_model, const Model** model);

/// Loads --data (default: the bundled Beckman file) and lays it out for the
/// model.
Status LoadInputs(Inputs* inputs);

/// Grid options from --grid (default: Beckman's grid for magic-trick),
/// --start, --threads and --progress.
Status MakeGridOptions(const ModelInfo& model, GridSearchOptions* options);

/// Fit options from --start, --fix, --bounds, --linear_solver,
/// --max_iterations and --threads.
Status MakeFitOptions(const ModelInfo& model, FitOptions* options);

/// Checks --format before any work is done.
Status CheckFormat();

/// Writes --json (atomically) and prints the report in --format on stdout.
/// Returns the exit code: 2 when the JSON cannot be written, 1 when a fit in
/// the report did not converge, else 0.
int Publish(const RunReport& report);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_PIPELINE_H_
