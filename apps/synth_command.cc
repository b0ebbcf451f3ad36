#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "flags.h"
#include "pipeline.h"
#include "tirefit/tirefit.h"

namespace tirefit::cli {
namespace {

// Unnamed inputs take Beckman's Do[..., {s, -0.2, 0.2, 0.02}, {f, 1, 8000, 500}].
Status InputRanges(const ModelInfo& model, std::vector<Range>* ranges) {
  for (const VariableInfo& input : model.inputs) {
    ranges->push_back(input.name == "fz" ? Range{1.0, 8000.0, 500.0} : Range{-0.2, 0.2, 0.02});
  }
  return ParseInputRanges(FLAGS_ranges, "--ranges", model, ranges);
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
  if (status.ok()) status = InputRanges(info, &options.inputs);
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
