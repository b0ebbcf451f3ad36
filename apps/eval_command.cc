#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "conditioning.h"
#include "flags.h"
#include "pipeline.h"

namespace tirefit::cli {
namespace {

// The data's columns and then the model's channels; a channel whose name the
// data already use (a measured fy, say) is written as NAME_model.
Status OutputDataset(const Inputs& inputs, const Dataset& input,
                     std::vector<std::vector<double>> outputs, Dataset* output) {
  *output = Dataset(input.source(), input.first_line());
  for (int j = 0; j < input.num_columns(); ++j) {
    Status status = output->AddColumn(input.column_names()[j], input.column(j));
    if (!status.ok()) return status;
  }
  const ModelInfo& info = inputs.model->info();
  for (int c = 0; c < info.num_channels(); ++c) {
    std::string name = info.channels[static_cast<size_t>(c)].default_column;
    if (input.FindColumn(name) >= 0) name += "_model";
    Status status = output->AddColumn(name, std::move(outputs[static_cast<size_t>(c)]));
    if (!status.ok()) return status;
  }
  return Status::Ok();
}

}  // namespace

int RunEval(const Run& run) {
  Inputs inputs;
  Status status = LoadModel(run, "", &inputs);
  if (status.ok() && run.flags.data.empty()) status = Status::InvalidInput("--data: required (the inputs to evaluate)");
  if (status.ok() && run.flags.out.empty()) status = Status::InvalidInput("--out: required (a CSV path, or - for stdout)");
  if (status.ok()) status = ParseParameterValues(run.flags.params, "--params", inputs.model->info(), &inputs.values);
  ColumnMap columns;
  if (status.ok()) status = ParseColumnMap(run.flags.columns, inputs.model->info(), &columns);
  Dataset input;
  if (status.ok()) status = ReadData(run, run.flags.data, &input);
  if (status.ok()) status = FilterDataset(run, &input, &inputs.conditioning_notes);
  if (status.ok()) status = MakeTireData(input, inputs.model->info(), columns, &inputs.data);
  if (!status.ok()) return run.console.Fail(status);
  const ModelInfo& info = inputs.model->info();
  WarnOfLoadsInKilonewtons(run, info, inputs.data);
  std::vector<std::vector<double>> outputs;
  PreparedInputs prepared;
  status = inputs.model->EvaluateRows(inputs.values, inputs.data, &outputs, &prepared);
  Dataset output;
  if (status.ok()) status = OutputDataset(inputs, input, std::move(outputs), &output);
  if (!status.ok()) return run.console.Fail(status);
  const std::string csv = FormatCsv(output);
  const bool to_stdout = run.flags.out == "-";
  const int code = to_stdout ? Emit(run, {}, csv) : Emit(run, {{run.flags.out, csv}}, "");
  if (code != 0) return code;
  // stdout (or --out) is data: what --where removed and what the rows
  // lacked go to stderr.
  PrintNotes(run, inputs.conditioning_notes);
  PrintNotes(run, InputNotes(info, inputs.data, prepared.clamped));
  if (!to_stdout) {
    run.console.Say("wrote " + std::to_string(output.num_rows()) + " rows to " + run.flags.out);
  }
  return 0;
}

}  // namespace tirefit::cli
