#include "command_line.h"
#include "commands.h"
#include "pipeline.h"

namespace tirefit::cli {

int RunGrid() {
  Inputs inputs;
  GridSearchOptions options;
  Status status = CheckFormat();
  if (status.ok()) status = LoadInputs(&inputs);
  if (status.ok()) status = MakeGridOptions(inputs.model->info(), &options);
  if (!status.ok()) return Fail(status);
  GridSearchSummary grid;
  status = GridSearch(*inputs.model, inputs.data, options, &grid);
  if (!status.ok()) return Fail(status);
  return Publish({&inputs.model->info(), inputs.data_path, inputs.data.num_rows(), &grid, nullptr});
}

}  // namespace tirefit::cli
