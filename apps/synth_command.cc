#include <cmath>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "flags.h"
#include "pipeline.h"
#include "tirefit/tirefit.h"

namespace tirefit::cli {
namespace {

// Unnamed inputs take their absent value where the model states one, else
// Beckman's Do[..., {s, -0.2, 0.2, 0.02}, {f, 1, 8000, 500}].
Status InputRanges(const Run& run, const ModelInfo& model, std::vector<Range>* ranges) {
  for (const VariableInfo& input : model.inputs) {
    if (!std::isnan(input.absent_value)) {
      ranges->push_back(Range{input.absent_value, input.absent_value, 1.0});
    } else {
      ranges->push_back(input.name == "fz" ? Range{1.0, 8000.0, 500.0} : Range{-0.2, 0.2, 0.02});
    }
  }
  return ParseInputRanges(run.flags.ranges, "--ranges", model, ranges);
}

// Column names: the model's defaults, renamed by --columns.
Status ColumnNames(const Run& run, const ModelInfo& model, std::vector<std::string>* names) {
  ColumnMap columns;
  Status status = ParseColumnMap(run.flags.columns, model, &columns);
  if (!status.ok()) return status;
  auto name = [&](const VariableInfo& variable) {
    const auto it = columns.find(variable.name);
    return it == columns.end() ? variable.default_column : it->second;
  };
  for (const VariableInfo& input : model.inputs) names->push_back(name(input));
  for (const VariableInfo& channel : model.channels) names->push_back(name(channel));
  return Status::Ok();
}

// --rig-run: the rig run RUN.json describes, as a TTC file.
int RunRigRun(const Run& run, const Inputs& inputs) {
  if (!run.flags.ranges.empty() || !run.flags.columns.empty() || run.flags.noise != 0.0) {
    return run.console.Fail(Status::InvalidInput(
        "--rig-run: not used with --ranges, --columns or --noise (RUN.json gives the run)"));
  }
  if (inputs.tir == nullptr) {
    return run.console.Fail(Status::InvalidInput("--rig-run: needs --tir (a Magic Formula property file)"));
  }
  if (run.flags.out.empty()) return run.console.Fail(Status::InvalidInput("--out: required (a .dat path, or - for stdout)"));
  std::string text;
  RigRunOptions rig_run;
  Status status = ReadFileToString(run.flags.rig_run, &text);
  if (status.ok()) status = ParseRigRun(text, run.flags.rig_run, &rig_run);
  std::vector<double> values = inputs.values;
  if (status.ok()) status = ParseParameterValues(run.flags.params, "--params", inputs.model->info(), &values);
  Dataset dataset;
  std::vector<int64_t> clamped;
  if (status.ok()) status = SynthesizeRigRun(*inputs.model, values, rig_run, &dataset, &clamped);
  std::string ttc;
  if (status.ok()) status = FormatTtc(dataset, rig_run.title, &ttc);
  if (!status.ok()) return run.console.Fail(status);
  const bool to_stdout = run.flags.out == "-";
  const int code = to_stdout ? Emit(run, {}, ttc) : Emit(run, {{run.flags.out, ttc}}, "");
  if (code != 0) return code;
  PrintNotes(run, ClampedNotes(inputs.model->info(), clamped));
  if (!to_stdout) {
    run.console.Say("wrote a rig run of " + std::to_string(dataset.num_rows()) + " samples to " + run.flags.out);
  }
  return 0;
}

}  // namespace

int RunSynth(const Run& run) {
  Inputs inputs;
  Status status = LoadModel(run, "pac89-fx", &inputs);
  if (!status.ok()) return run.console.Fail(status);
  if (!run.flags.rig_run.empty()) return RunRigRun(run, inputs);
  const ModelInfo& info = inputs.model->info();
  SynthOptions options;
  options.parameters = inputs.values;
  options.noise = run.flags.noise;
  options.seed = run.flags.seed;
  status = ParseParameterValues(run.flags.params, "--params", info, &options.parameters);
  if (status.ok()) status = InputRanges(run, info, &options.inputs);
  if (status.ok()) status = ColumnNames(run, info, &options.column_names);
  if (status.ok() && run.flags.out.empty()) status = Status::InvalidInput("--out: required (a CSV path, or - for stdout)");
  if (status.ok() && !(std::isfinite(run.flags.noise) && run.flags.noise >= 0.0)) {
    status = Status::InvalidInput("--noise: must be finite and >= 0 (a standard deviation)");
  }
  if (!status.ok()) return run.console.Fail(status);

  Dataset dataset;
  std::vector<int64_t> clamped;
  status = Synthesize(*inputs.model, options, &dataset, &clamped);
  if (!status.ok()) return run.console.Fail(status);
  const std::string csv = FormatCsv(dataset);
  const bool to_stdout = run.flags.out == "-";
  const int code = to_stdout ? Emit(run, {}, csv) : Emit(run, {{run.flags.out, csv}}, "");
  if (code != 0) return code;
  // The rows hold the inputs asked for, the channels the clamped inputs' values.
  PrintNotes(run, ClampedNotes(info, clamped));
  if (!to_stdout) {
    run.console.Say("wrote " + std::to_string(dataset.num_rows()) + " rows to " + run.flags.out);
  }
  return 0;
}

}  // namespace tirefit::cli
