#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "flags.h"
#include "pipeline.h"
#include "tirefit/tirefit.h"

namespace tirefit::cli {
namespace {

// Beckman's Do[..., {s, -0.2, 0.2, 0.02}, {f, 1, 8000, 500}].
constexpr char kBeckmanSlips[] = "-0.2:0.2:0.02";
constexpr char kBeckmanLoads[] = "1:8000:500";

// Input ranges from --ranges=VAR=lo:hi:step,...; unnamed inputs take
// Beckman's ranges.
Status ParseInputRanges(const ModelInfo& model, std::vector<Range>* ranges) {
  std::vector<std::string> specs(model.inputs.size());
  for (size_t k = 0; k < model.inputs.size(); ++k) {
    specs[k] = model.inputs[k].name == "fz" ? kBeckmanLoads : kBeckmanSlips;
  }
  std::vector<bool> seen(model.inputs.size(), false);
  std::string rest = FLAGS_ranges;
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    const std::string item = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    const size_t equals = item.find('=');
    size_t k = 0;
    while (k < model.inputs.size() && model.inputs[k].name != item.substr(0, equals)) ++k;
    if (equals == std::string::npos || k == model.inputs.size()) {
      return Status::InvalidInput("--ranges: '" + item + "' is not VAR=lo:hi:step for an input of " +
                                  model.name);
    }
    if (seen[k]) return Status::InvalidInput("--ranges: input '" + model.inputs[k].name + "' given twice");
    seen[k] = true;
    specs[k] = item.substr(equals + 1);
  }
  ranges->resize(specs.size());
  for (size_t k = 0; k < specs.size(); ++k) {
    Status status = ParseRange(specs[k], "--ranges " + model.inputs[k].name, &(*ranges)[k]);
    if (!status.ok()) return status;
  }
  return Status::Ok();
}

// Output column names: the model's defaults, renamed by --columns.
Status ColumnNames(const ModelInfo& model, std::vector<std::string>* names) {
  ColumnMap columns;
  Status status = ParseColumnMap(FLAGS_columns, model, &columns);
  if (!status.ok()) return status;
  for (const VariableInfo& input : model.inputs) {
    const auto it = columns.find(input.name);
    names->push_back(it == columns.end() ? input.default_column : it->second);
  }
  const auto it = columns.find(model.output.name);
  names->push_back(it == columns.end() ? model.output.default_column : it->second);
  return Status::Ok();
}

}  // namespace

int RunSynth() {
  const Model* model = nullptr;
  Status status = ResolveModel("pac89-fx", &model);
  if (!status.ok()) return Fail(status);
  const ModelInfo& info = model->info();
  SynthOptions options;
  options.parameters = info.StartValues();
  options.noise = FLAGS_noise;
  options.seed = FLAGS_seed;
  status = ParseParameterValues(FLAGS_params, "--params", info, &options.parameters);
  if (status.ok()) status = ParseInputRanges(info, &options.inputs);
  if (status.ok()) status = ColumnNames(info, &options.column_names);
  if (status.ok() && FLAGS_out.empty()) status = Status::InvalidInput("--out: required (a CSV path, or - for stdout)");
  if (status.ok() && !(FLAGS_noise >= 0.0)) status = Status::InvalidInput("--noise: must be >= 0");
  if (!status.ok()) return Fail(status);

  Dataset dataset;
  status = Synthesize(*model, options, &dataset);
  if (!status.ok()) return Fail(status);
  const std::string csv = FormatCsv(dataset);
  if (FLAGS_out == "-") {
    std::fwrite(csv.data(), 1, csv.size(), stdout);
    return 0;
  }
  status = WriteFileAtomically(FLAGS_out, csv);
  if (!status.ok()) return Fail(status);
  std::fprintf(stderr, "tirefit: wrote %lld rows to %s\n", static_cast<long long>(dataset.num_rows()),
               FLAGS_out.c_str());
  return 0;
}

}  // namespace tirefit::cli
