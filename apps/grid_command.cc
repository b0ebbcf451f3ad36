#include "command_line.h"
#include "commands.h"
#include "conditioning.h"
#include "fit_outputs.h"
#include "pipeline.h"

namespace tirefit::cli {
namespace {

// The parameters the axes search: the free set whose channels a grid
// fits by default, as a fit's follow --free.
std::vector<bool> SearchedParameters(const ModelInfo& model, const std::vector<GridAxis>& axes) {
  std::vector<bool> searched(static_cast<size_t>(model.num_parameters()), false);
  for (const GridAxis& axis : axes) searched[static_cast<size_t>(axis.parameter)] = true;
  return searched;
}

}  // namespace

int RunGrid(const Run& run) {
  Inputs inputs;
  std::unique_ptr<Objective> objective;
  GridSearchOptions options;
  Status status = CheckFormat(run);
  if (status.ok()) status = CheckFitOutputs(run);
  if (status.ok()) status = LoadInputs(run, &inputs);
  if (status.ok()) status = MakeGridOptions(run, inputs, &options);
  if (status.ok()) {
    const std::vector<bool> searched = SearchedParameters(inputs.model->info(), options.axes);
    status = MakeObjective(run, inputs, searched, &objective);
  }
  if (status.ok()) status = DecimateData(run, &inputs, &objective);
  if (!status.ok()) return run.console.Fail(status);
  GridSearchSummary grid;
  status = GridSearch(*objective, options, &grid);
  if (!status.ok()) return run.console.Fail(status);
  AddObjectiveNotes(*objective, &inputs);
  std::vector<FileContents> files;
  StagedFigures figures;
  status = AddFitOutputs(run, *objective, &options, &grid, nullptr, &files, &figures);
  if (!status.ok()) return run.console.Fail(status);
  return Publish(run, MakeReport(inputs, &grid, nullptr), std::move(files), &figures);
}

}  // namespace tirefit::cli
