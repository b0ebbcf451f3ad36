#include "command_line.h"
#include "commands.h"
#include "pipeline.h"

namespace tirefit::cli {

int RunFit() {
  Inputs inputs;
  FitOptions options;
  Status status = CheckFormat();
  if (status.ok()) status = LoadInputs(&inputs);
  if (status.ok()) status = MakeFitOptions(inputs.model->info(), &options);
  if (!status.ok()) return Fail(status);
  FitSummary fit;
  status = Fit(*inputs.model, inputs.data, options, &fit);
  if (!status.ok()) return Fail(status);
  return Publish({&inputs.model->info(), inputs.data_path, inputs.data.num_rows(), nullptr, &fit});
}

}  // namespace tirefit::cli
