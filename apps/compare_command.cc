#include "command_line.h"
#include "commands.h"
#include "conditioning.h"
#include "fit_outputs.h"
#include "pipeline.h"

namespace tirefit::cli {

// Grid first, then Ceres from the grid's best cell, on the same data.
int RunCompare(const Run& run) {
  Inputs inputs;
  std::vector<bool> free;
  std::unique_ptr<Objective> objective;
  GridSearchOptions grid_options;
  FitOptions fit_options;
  Status status = CheckFormat(run);
  if (status.ok()) status = CheckFitOutputs(run);
  if (status.ok()) status = LoadInputs(run, &inputs);
  if (status.ok()) status = ParseFreeFlags(run, inputs.model->info(), &free);
  if (status.ok()) status = MakeObjective(run, inputs, free, &objective);
  if (status.ok()) status = DecimateData(run, &inputs, &objective);
  if (status.ok()) status = MakeGridOptions(run, inputs, &grid_options);
  if (status.ok()) status = MakeFitOptions(run, &fit_options);
  if (!status.ok()) return run.console.Fail(status);

  GridSearchSummary grid;
  status = GridSearch(*objective, grid_options, &grid);
  if (!status.ok()) return run.console.Fail(status);
  FitSummary fit;
  status = Fit(*objective, grid.parameters, fit_options, &fit);
  if (!status.ok()) return run.console.Fail(status);
  AddObjectiveNotes(*objective, &inputs);
  std::vector<FileContents> files;
  StagedFigures figures;
  status = AddFitOutputs(run, *objective, &grid_options, &grid, &fit, &files, &figures);
  if (!status.ok()) return run.console.Fail(status);
  return Publish(run, MakeReport(inputs, &grid, &fit), std::move(files), &figures);
}

}  // namespace tirefit::cli
