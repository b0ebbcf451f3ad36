#include "command_line.h"
#include "commands.h"
#include "pipeline.h"

namespace tirefit::cli {

// Grid first, then Ceres from the grid's best cell, on the same data.
int RunCompare() {
  Inputs inputs;
  GridSearchOptions grid_options;
  FitOptions fit_options;
  Status status = CheckFormat();
  if (status.ok()) status = LoadInputs(&inputs);
  if (status.ok()) status = MakeGridOptions(inputs.model->info(), &grid_options);
  if (status.ok()) status = MakeFitOptions(inputs.model->info(), &fit_options);
  if (!status.ok()) return Fail(status);

  GridSearchSummary grid;
  status = GridSearch(*inputs.model, inputs.data, grid_options, &grid);
  if (!status.ok()) return Fail(status);
  fit_options.start = grid.parameters;
  FitSummary fit;
  status = Fit(*inputs.model, inputs.data, fit_options, &fit);
  if (!status.ok()) return Fail(status);
  return Publish({&inputs.model->info(), inputs.data_path, inputs.data.num_rows(), &grid, &fit});
}

}  // namespace tirefit::cli
