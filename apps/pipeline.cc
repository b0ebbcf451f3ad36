#include "pipeline.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>

#include "command_line.h"
#include "flags.h"

namespace tirefit::cli {
namespace {

constexpr char kBeckmanGrid[] = "A=9.5:9.75:0.125,B=30.5:31.5:0.125,P=2.25:2.5:0.125";

std::string BundledDataset() {
  struct stat info;
  if (stat(TIREFIT_SOURCE_DATASET, &info) == 0) return TIREFIT_SOURCE_DATASET;
  return TIREFIT_INSTALLED_DATASET;
}

std::string ModelList() {
  std::string list;
  for (const std::string& name : ModelNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// Loads are in N; a rig file in kN fits "successfully" against the bounds.
void WarnOfLoadsInKilonewtons(const Inputs& inputs) {
  const FitData& data = inputs.data;
  if (data.load_input < 0) return;
  double largest = 0.0;
  for (int64_t r = 0; r < data.num_rows(); ++r) {
    largest = std::max(largest, data.row_inputs(r)[data.load_input]);
  }
  if (largest > 0.0 && largest < 50.0) {
    std::fprintf(stderr,
                 "tirefit: warning: %s: every load is below 50 N; loads are read in N "
                 "(are these kN?)\n",
                 inputs.data_path.c_str());
  }
}

}  // namespace

Status ResolveModel(const std::string& default_model, const Model** model) {
  const std::string name = FLAGS_model.empty() ? default_model : FLAGS_model;
  *model = FindModel(name);
  if (*model == nullptr) {
    return Status::InvalidInput("--model: unknown model '" + name + "' (models: " + ModelList() +
                                ")");
  }
  return Status::Ok();
}

Status LoadInputs(Inputs* inputs) {
  Status status = ResolveModel("magic-trick", &inputs->model);
  if (!status.ok()) return status;
  const ModelInfo& info = inputs->model->info();
  ColumnMap columns;
  status = ParseColumnMap(FLAGS_columns, info, &columns);
  if (!status.ok()) return status;
  inputs->data_path = FLAGS_data.empty() ? BundledDataset() : FLAGS_data;
  Dataset dataset;
  status = ReadCsv(inputs->data_path, &dataset);
  if (status.ok()) status = MakeFitData(dataset, info, columns, &inputs->data);
  if (status.ok()) WarnOfLoadsInKilonewtons(*inputs);
  return status;
}

Status MakeGridOptions(const ModelInfo& model, GridSearchOptions* options) {
  std::string spec = FLAGS_grid;
  if (spec.empty()) {
    if (model.name != "magic-trick") {
      return Status::InvalidInput("--grid: required for model " + model.name +
                                  " (NAME=lo:hi:step,...; parameters: " + model.ParameterList() +
                                  ")");
    }
    spec = kBeckmanGrid;
  }
  Status status = ParseGridAxes(spec, "--grid", model, &options->axes);
  if (!status.ok()) return status;
  options->fixed_values = model.StartValues();
  status = ParseParameterValues(FLAGS_start, "--start", model, &options->fixed_values);
  if (!status.ok()) return status;
  options->num_threads = FLAGS_threads;
  options->show_progress = FLAGS_progress;
  if (FLAGS_threads < 0) return Status::InvalidInput("--threads: must be >= 0");
  std::string error;
  if (!options->IsValid(model, &error)) return Status::InvalidInput(error);
  return Status::Ok();
}

Status MakeFitOptions(const ModelInfo& model, FitOptions* options) {
  options->start = model.StartValues();
  Status status = ParseParameterValues(FLAGS_start, "--start", model, &options->start);
  if (!status.ok()) return status;
  status = ParseParameterNames(FLAGS_fix, "--fix", model, &options->fixed);
  if (!status.ok()) return status;
  options->use_bounds = FLAGS_bounds;
  if (!StringToLinearSolver(FLAGS_linear_solver, &options->linear_solver)) {
    return Status::InvalidInput("--linear_solver: '" + FLAGS_linear_solver +
                                "' is not dense-qr or dense-normal-cholesky");
  }
  options->max_iterations = FLAGS_max_iterations;
  options->num_threads = FLAGS_threads;
  if (FLAGS_max_iterations <= 0) return Status::InvalidInput("--max_iterations: must be > 0");
  if (FLAGS_threads < 0) return Status::InvalidInput("--threads: must be >= 0");
  return Status::Ok();
}

Status CheckFormat() {
  if (MakeReporter(FLAGS_format) == nullptr) {
    return Status::InvalidInput("--format: '" + FLAGS_format + "' is not console, json or csv");
  }
  return Status::Ok();
}

int Publish(const RunReport& report) {
  if (!FLAGS_json.empty()) {
    Status status = WriteFileAtomically(FLAGS_json, JsonReporter().Format(report));
    if (!status.ok()) return Fail(status);
  }
  std::fputs(MakeReporter(FLAGS_format)->Format(report).c_str(), stdout);
  std::fflush(stdout);
  if (report.fit != nullptr && !report.fit->converged) {
    std::fprintf(stderr, "tirefit: the fit did not converge: %s: %s\n",
                 report.fit->termination.c_str(), report.fit->message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace tirefit::cli
