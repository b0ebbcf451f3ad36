#include "pipeline.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "batch_summary.h"
#include "command_line.h"
#include "conditioning.h"
#include "dataset_cache.h"
#include "flags.h"
#include "weighting.h"
#include "written_files.h"
#include "tirefit/report/plots.h"

namespace tirefit::cli {
namespace {

constexpr char kBeckmanGrid[] = "A=9.5:9.75:0.125,B=30.5:31.5:0.125,P=2.25:2.5:0.125";

// The folder of the running binary, with its slash ("" when unknown).
std::string BinaryFolder() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (n <= 0) return "";
  const std::string binary(path, static_cast<size_t>(n));
  return binary.substr(0, binary.rfind('/') + 1);
}

// The bundled Beckman file: beside an installed binary, else in the source
// tree the binary was built from.
std::string BundledDataset() {
  const std::string folder = BinaryFolder();
  if (folder.empty()) return TIREFIT_SOURCE_DATASET;
  const std::string installed =
      std::filesystem::path(folder + TIREFIT_DATASET_FROM_BINARY).lexically_normal().string();
  struct stat info;
  return stat(installed.c_str(), &info) == 0 ? installed : TIREFIT_SOURCE_DATASET;
}

std::string ModelList() {
  std::string list;
  for (const std::string& name : ModelNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// "0 rad", "16.7 m/s", "0" (a dimensionless value has no unit).
std::string WithUnit(double value, const std::string& unit) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.10g", value);
  return unit.empty() || unit == "1" ? text : text + (" " + unit);
}

// The columns LoadInputs reads of the data: the model's (ColumnsForModel),
// --where's and --weights'.
std::vector<std::string> ColumnsRead(const Run& run, const ModelInfo& info,
                                     const ColumnMap& columns) {
  std::vector<std::string> names = ColumnsForModel(info, columns);
  std::vector<RowRange> ranges;
  if (ParseRowRanges(run.flags.where, &ranges).ok()) {  // else FilterDataset says what is wrong
    for (const RowRange& range : ranges) names.push_back(range.column);
  }
  if (!run.flags.weights.empty()) names.push_back(run.flags.weights);
  return names;
}

}  // namespace

Status LoadModel(const Run& run, const std::string& default_model, Inputs* inputs) {
  if (!run.flags.tir.empty()) {
    if (!run.flags.model.empty()) return Status::InvalidInput("--model and --tir: give one or the other");
    inputs->tir = std::make_unique<MagicFormulaFile>();
    Status status = ReadMagicFormulaFile(run.flags.tir, inputs->tir.get());
    if (!status.ok()) return status;
    inputs->model = inputs->tir->model.get();
    inputs->values = inputs->tir->values;
    inputs->model_source = run.flags.tir;
    return Status::Ok();
  }
  const std::string name = run.flags.model.empty() ? default_model : run.flags.model;
  if (name.empty()) return Status::InvalidInput("--tir or --model: required (the model to use)");
  inputs->model = FindModel(name);
  if (inputs->model == nullptr) {
    return Status::InvalidInput("--model: unknown model '" + name + "' (models: " + ModelList() +
                                ")");
  }
  inputs->values = inputs->model->info().DefaultValues();
  return Status::Ok();
}

std::vector<std::string> ColumnsToRead(const Run& run) {
  Inputs inputs;
  ColumnMap columns;
  if (!LoadModel(run, "magic-trick", &inputs).ok() ||
      !ParseColumnMap(run.flags.columns, inputs.model->info(), &columns).ok()) {
    return {};
  }
  return ColumnsRead(run, inputs.model->info(), columns);
}

std::string ColumnsKey(const Settings& flags) {
  return flags.tir + '\0' + flags.model + '\0' + flags.columns + '\0' + flags.where + '\0' +
         flags.weights;
}

Status LoadInputs(const Run& run, Inputs* inputs) {
  Status status = LoadModel(run, "magic-trick", inputs);
  if (!status.ok()) return status;
  const ModelInfo& info = inputs->model->info();
  ColumnMap columns;
  status = ParseColumnMap(run.flags.columns, info, &columns);
  if (!status.ok()) return status;
  std::shared_ptr<const Dataset> file;
  status = ReadSharedData(run, ColumnsRead(run, info, columns), &file);
  if (!status.ok()) return status;
  Dataset filtered;  // --where keeps some rows of a copy: a batch shares the file
  if (!run.flags.where.empty()) {
    filtered = *file;
    status = FilterDataset(run, &filtered, &inputs->conditioning_notes);
  }
  const Dataset& dataset = run.flags.where.empty() ? *file : filtered;
  if (status.ok()) status = MakeTireData(dataset, info, columns, &inputs->data);
  if (status.ok() && !run.flags.weights.empty()) {
    status = ReadWeightColumn(dataset, run.flags.weights, &inputs->data);
  }
  if (!status.ok()) return status;
  inputs->data_path = dataset.source();
  WarnOfLoadsInKilonewtons(run, info, inputs->data);
  return Status::Ok();
}

Status MakeDataFileOptions(const Run& run, DataFileOptions* options) {
  if (!StringToDataFormat(run.flags.data_format, &options->format)) {
    return Status::InvalidInput("--data-format: '" + run.flags.data_format +
                                "' is not auto, csv, ttc or mat");
  }
  if (!ParseCsvDelimiter(run.flags.delimiter, &options->csv.delimiter)) {
    return Status::InvalidInput("--delimiter: '" + run.flags.delimiter + "' is not ',', ';' or tab");
  }
  options->units = run.flags.units;
  Axes axes = Axes::kIsoW;
  if (!run.flags.axes.empty() && !StringToAxes(run.flags.axes, &axes)) {
    return Status::InvalidInput("--axes: '" + run.flags.axes + "' is not iso or sae");
  }
  if (!run.flags.axes.empty()) options->axes = axes;
  return Status::Ok();
}

Status ReadData(const Run& run, const std::string& path, Dataset* dataset) {
  DataFileOptions options;
  Status status = MakeDataFileOptions(run, &options);
  if (!status.ok()) return status;
  return ReadDataFile(path, options, dataset);
}

std::string DataPath(const Settings& flags) {
  return flags.data.empty() ? BundledDataset() : flags.data;
}

std::string DataKey(const Settings& flags) {
  return DatasetCache::Key(DataPath(flags), flags.data_format + '\0' + flags.delimiter + '\0' +
                                                flags.units + '\0' + flags.axes);
}

Status ReadSharedData(const Run& run, const std::vector<std::string>& columns,
                      std::shared_ptr<const Dataset>* dataset) {
  DataFileOptions options;
  Status status = MakeDataFileOptions(run, &options);
  if (!status.ok()) return status;
  if (run.datasets != nullptr) {
    return run.datasets->Get(DataKey(run.flags), DataPath(run.flags), options, dataset);
  }
  options.columns = columns;
  auto read = std::make_shared<Dataset>();
  status = ReadDataFile(DataPath(run.flags), options, read.get());
  *dataset = std::move(read);
  return status;
}

// Loads are in N; a rig file in kN fits "successfully" against the bounds.
void WarnOfLoadsInKilonewtons(const Run& run, const ModelInfo& model, const TireData& data) {
  const int load = model.FindInput("fz");
  if (load < 0 || data.input_columns[static_cast<size_t>(load)].empty()) return;
  const std::vector<double>& fz = data.inputs[static_cast<size_t>(load)];
  const double largest = *std::max_element(fz.begin(), fz.end());
  if (largest > 0.0 && largest < 50.0) {
    run.console.Say("warning: " + data.source +
                    ": every load is below 50 N; loads are read in N (are these kN?)");
  }
}

Status ParseFreeFlags(const Run& run, const ModelInfo& model, std::vector<bool>* free) {
  if (!run.flags.free.empty() && !run.flags.fix.empty()) {
    return Status::InvalidInput("--free and --fix: give one or the other");
  }
  if (!run.flags.free.empty()) return ParseParameterSelection(run.flags.free, "--free", model, free);
  std::vector<bool> fixed(static_cast<size_t>(model.num_parameters()), false);
  Status status = ParseParameterSelection(run.flags.fix, "--fix", model, &fixed);
  if (!status.ok()) return status;
  *free = model.UsedParameters();
  for (size_t i = 0; i < fixed.size(); ++i) (*free)[i] = (*free)[i] && !fixed[i];
  return Status::Ok();
}

Status MakeObjective(const Run& run, const Inputs& inputs, const std::vector<bool>& free,
                     std::unique_ptr<Objective>* objective) {
  ObjectiveOptions options;
  options.use_bounds = run.flags.bounds;
  options.free = free;
  options.channels = SplitCommaList(run.flags.channels);
  Status status = MakeBinOptions(run, &options.bins);
  if (status.ok()) status = MakeWeightingOptions(run, &options);
  if (!status.ok()) return status;
  return Objective::Create(*inputs.model, inputs.data, options, objective);
}

Status MakeStart(const Run& run, const Inputs& inputs, std::vector<double>* start) {
  *start = inputs.values;
  return ParseParameterValues(run.flags.start, "--start", inputs.model->info(), start);
}

Status MakeGridOptions(const Run& run, const Inputs& inputs, GridSearchOptions* options) {
  const ModelInfo& model = inputs.model->info();
  std::string spec = run.flags.grid;
  if (spec.empty()) {
    if (model.name != "magic-trick") {
      return Status::InvalidInput("--grid: required for model " + model.name +
                                  " (NAME=lo:hi:step,...; parameters: " + model.ParameterList() +
                                  ")");
    }
    spec = kBeckmanGrid;
  }
  Status status = ParseGridAxes(spec, "--grid", model, &options->axes);
  if (status.ok()) status = MakeStart(run, inputs, &options->fixed_values);
  if (!status.ok()) return status;
  options->num_threads = run.flags.threads;
  options->show_progress = run.flags.progress;
  if (run.flags.threads < 0) return Status::InvalidInput("--threads: must be >= 0");
  std::string error;
  if (!options->IsValid(model, &error)) return Status::InvalidInput(error);
  return Status::Ok();
}

Status MakeFitOptions(const Run& run, FitOptions* options) {
  if (!StringToLinearSolver(run.flags.linear_solver, &options->linear_solver)) {
    return Status::InvalidInput("--linear_solver: '" + run.flags.linear_solver +
                                "' is not dense-qr or dense-normal-cholesky");
  }
  if (!StringToCurvature(run.flags.curvature, &options->curvature)) {
    return Status::InvalidInput("--curvature: '" + run.flags.curvature +
                                "' is not full or gauss-newton");
  }
  options->max_iterations = run.flags.max_iterations;
  options->num_threads = run.flags.threads;
  // A batch row's standard errors reach only its json report (the summary
  // has none): without one they are not estimated, a tenth of a small fit.
  options->compute_standard_errors = run.row == nullptr || !run.flags.json.empty();
  if (run.flags.max_iterations <= 0) return Status::InvalidInput("--max_iterations: must be > 0");
  if (run.flags.threads < 0) return Status::InvalidInput("--threads: must be >= 0");
  return Status::Ok();
}

Status CheckFormat(const Run& run) {
  if (MakeReporter(run.flags.format) == nullptr) {
    return Status::InvalidInput("--format: '" + run.flags.format + "' is not console, json or csv");
  }
  return Status::Ok();
}

std::vector<std::string> ClampedNotes(const ModelInfo& model, const std::vector<int64_t>& clamped) {
  std::vector<std::string> notes;
  for (size_t k = 0; k < clamped.size(); ++k) {
    if (clamped[k] == 0) continue;
    notes.push_back(model.inputs[k].name + ": " + std::to_string(clamped[k]) +
                    (clamped[k] == 1 ? " row" : " rows") +
                    " outside the model's valid range, clamped to it");
  }
  return notes;
}

std::vector<std::string> InputNotes(const ModelInfo& model, const TireData& data,
                                    const std::vector<int64_t>& clamped) {
  std::vector<std::string> notes;
  for (int k = 0; k < model.num_inputs(); ++k) {
    if (!data.input_columns[static_cast<size_t>(k)].empty()) continue;
    const VariableInfo& input = model.inputs[static_cast<size_t>(k)];
    notes.push_back(input.name + ": no column '" + input.default_column + "' in the data; " +
                    WithUnit(input.absent_value, input.unit) + " on every row");
  }
  for (const std::string& note : ClampedNotes(model, clamped)) notes.push_back(note);
  return notes;
}

void PrintNotes(const Run& run, const std::vector<std::string>& notes) {
  for (const std::string& note : notes) run.console.Say("note: " + note);
}

void AddObjectiveNotes(const Objective& objective, Inputs* inputs) {
  inputs->notes = inputs->conditioning_notes;
  for (const std::string& note : InputNotes(objective.info(), inputs->data, objective.inputs().clamped)) {
    inputs->notes.push_back(note);
  }
  for (const std::string& note : BinNotes(objective)) inputs->notes.push_back(note);
}

RunReport MakeReport(const Inputs& inputs, const GridSearchSummary* grid, const FitSummary* fit,
                     const SeedingSummary* seeding) {
  RunReport report;
  report.model = &inputs.model->info();
  report.data_path = inputs.data_path;
  report.reading = inputs.data.reading;
  report.rows = inputs.data.num_rows();
  report.grid = grid;
  report.fit = fit;
  report.seeding = seeding;
  report.model_source = inputs.model_source;
  report.notes = inputs.notes;
  return report;
}

Status CheckTirOut(const Run& run) {
  if (!run.flags.tir_out.empty() && run.flags.tir.empty()) {
    return Status::InvalidInput("--tir_out: needs --tir (the file the fitted values go into)");
  }
  return Status::Ok();
}

Status AddTirOut(const Run& run, const Inputs& inputs, const std::vector<double>& values,
                 std::vector<FileContents>* files) {
  if (run.flags.tir_out.empty()) return Status::Ok();
  std::vector<TirChange> changes;
  Status status = MagicFormulaChanges(*inputs.tir, values, &changes);
  std::string text;
  if (status.ok()) status = inputs.tir->file.Format(changes, &text);
  if (!status.ok()) return status;
  files->push_back({run.flags.tir_out, std::move(text)});
  return Status::Ok();
}

void SayTirOutNotWritten(const Run& run, const std::string& why) {
  if (run.flags.tir_out.empty()) return;
  run.console.Say("--tir-out: " + run.flags.tir_out + " not written: " + why);
}

int Emit(const Run& run, const std::vector<FileContents>& files, const std::string& text,
         StagedFigures* figures) {
  Status status =
      WriteFilesAtomically(files, run.written != nullptr ? FileSync::kLater : FileSync::kEach);
  if (status.ok() && figures != nullptr) status = figures->Commit();
  if (!status.ok()) return run.console.Fail(status);
  if (run.written != nullptr) {
    std::vector<std::string> paths = figures != nullptr ? figures->paths() : std::vector<std::string>();
    for (const FileContents& file : files) paths.push_back(file.path);
    run.written->Add(paths);
  }
  run.console.Print(text);
  return 0;
}

int Publish(const Run& run, const RunReport& report, std::vector<FileContents> files, StagedFigures* figures) {
  if (!run.flags.json.empty()) files.push_back({run.flags.json, JsonReporter().Format(report)});
  if (run.row != nullptr && report.fit != nullptr) RecordFit(report, run.row);
  const std::string text =
      run.console.capturing() ? "" : MakeReporter(run.flags.format)->Format(report);
  const int code = Emit(run, files, text, figures);
  if (code != 0) return code;
  if (report.fit != nullptr && !report.fit->converged) {
    run.console.Say("the fit did not converge: " + report.fit->termination + ": " +
                    report.fit->message);
    return 1;
  }
  return 0;
}

}  // namespace tirefit::cli
