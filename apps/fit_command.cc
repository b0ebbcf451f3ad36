#include <cstdio>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "commands.h"
#include "conditioning.h"
#include "fit_outputs.h"
#include "flags.h"
#include "pipeline.h"
#include "weighting.h"

namespace tirefit::cli {
namespace {

using Json = nlohmann::ordered_json;

Status MakeSeedingOptions(const Run& run, SeedingOptions* seeding) {
  if (!StringToSeeding(run.flags.seeding, &seeding->seeding)) {
    return Status::InvalidInput("--seeding: '" + run.flags.seeding + "' is not default or none");
  }
  return Status::Ok();
}

// The flags whose values a plan's stages give instead, each by its key.
Status CheckPlanFlags(const Run& run) {
  const struct {
    const std::string& value;
    const char* flag;
    const char* key;
  } replaced[] = {{run.flags.data, "--data", "data"},
                  {run.flags.free, "--free", "free"},
                  {run.flags.fix, "--fix", "free"},
                  {run.flags.channels, "--channels", "channels"},
                  {run.flags.columns, "--columns", "columns"},
                  {run.flags.where, "--where", "where"}};
  for (const auto& flag : replaced) {
    if (flag.value.empty()) continue;
    return Status::InvalidInput(std::string(flag.flag) + ": not used with --plan (each stage " +
                                "gives its \"" + flag.key + "\")");
  }
  const std::pair<const std::string&, const char*> per_fit[] = {
      {run.flags.residuals, "--residuals"}, {run.flags.plot, "--plot"}, {run.flags.contour, "--contour"},
      {run.flags.weights, "--weights"}};
  for (const auto& [value, flag] : per_fit) {
    if (!value.empty()) return Status::InvalidInput(std::string(flag) + ": not used with --plan");
  }
  if (run.flags.points_per_bin != 0) return Status::InvalidInput("--points-per-bin: not used with --plan");
  return Status::Ok();
}

// The report of one stage, with the notes on how its data met the model.
RunReport StageReport(const Inputs& inputs, const StageResult& result) {
  RunReport report = MakeReport(inputs, nullptr, &result.fit, &result.seeding);
  report.data_path = result.stage.data;
  report.rows = result.data.num_rows();
  report.reading = result.data.reading;
  report.notes = result.notes;
  for (const std::string& note : InputNotes(inputs.model->info(), result.data, result.clamped)) {
    report.notes.push_back(note);
  }
  return report;
}

// The plan's JSON document: every stage that ran, in order.
std::string PlanJson(const Run& run, const Inputs& inputs, const FitPlan& plan,
                     const std::vector<StageResult>& results, bool converged) {
  Json stages = Json::array();
  for (const StageResult& result : results) {
    Json stage = {{"name", result.stage.name}, {"free", result.stage.free}};
    stage["report"] = Json::parse(JsonReporter().Format(StageReport(inputs, result)));
    stages.push_back(stage);
  }
  Json json = {{"plan", run.flags.plan}};
  if (!inputs.model_source.empty()) json["model_source"] = inputs.model_source;
  json["converged"] = converged;
  json["stages_in_plan"] = plan.stages.size();
  json["stages_run"] = results.size();
  json["stages"] = stages;
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

// The stages' reports under "==== stage I/N" lines, and where the plan
// stopped if it did.
std::string PlanConsole(const Inputs& inputs, const FitPlan& plan,
                        const std::vector<StageResult>& results, bool converged) {
  const std::string of = "/" + std::to_string(plan.stages.size());
  std::string text;
  for (size_t i = 0; i < results.size(); ++i) {
    const StageResult& result = results[i];
    text += "==== stage " + std::to_string(i + 1) + of + ": " + result.stage.name + " (free: " +
            result.stage.free + ")\n" + ConsoleReporter().Format(StageReport(inputs, result)) +
            "\n";
  }
  if (!converged) {
    const std::string next = std::to_string(results.size() + 1);
    const std::string last = std::to_string(plan.stages.size());
    text += "==== plan stopped after stage " + std::to_string(results.size()) + of + ": '" +
            results.back().stage.name + "' did not converge; " +
            (next == last ? "stage " + next + " was" : "stages " + next + "-" + last + " were") +
            " not run\n";
  }
  return text;
}

// One CSV: the stages' reports in order, each line led by its stage's name.
std::string PlanCsv(const Inputs& inputs, const std::vector<StageResult>& results) {
  std::string text = "stage,quantity,fit\n";
  for (const StageResult& result : results) {
    const std::string csv = CsvReporter().Format(StageReport(inputs, result));
    const std::string stage = CsvCell(result.stage.name);
    for (size_t begin = csv.find('\n') + 1; begin < csv.size();) {  // after the header
      const size_t end = csv.find('\n', begin) + 1;
      text += stage + "," + csv.substr(begin, end - begin);
      begin = end;
    }
  }
  return text;
}

int PublishPlan(const Run& run, const Inputs& inputs, const FitPlan& plan, const std::vector<StageResult>& results,
                std::vector<FileContents> files) {
  const bool converged = results.size() == plan.stages.size() && results.back().fit.converged;
  const std::string json = PlanJson(run, inputs, plan, results, converged);
  if (!run.flags.json.empty()) files.push_back({run.flags.json, json});
  const std::string text = run.flags.format == "json"  ? json
                           : run.flags.format == "csv" ? PlanCsv(inputs, results)
                                                   : PlanConsole(inputs, plan, results, converged);
  const int code = Emit(run, files, text);
  if (code != 0 || converged) return code;
  const StageResult& last = results.back();
  run.console.Say("stage '" + last.stage.name + "' did not converge: " + last.fit.termination +
                  ": " + last.fit.message + " (plan stopped: " + std::to_string(results.size()) +
                  " of " + std::to_string(plan.stages.size()) + " stages ran)");
  SayTirOutNotWritten(run, "stage '" + last.stage.name + "' did not converge");
  return 1;
}

int RunPlan(const Run& run) {
  Inputs inputs;
  FitPlan plan;
  FitOptions options;
  SeedingOptions seeding;
  std::vector<double> start;
  Status status = CheckFormat(run);
  if (status.ok()) status = CheckPlanFlags(run);
  if (status.ok()) status = CheckTirOut(run);
  if (status.ok()) status = LoadModel(run, "magic-trick", &inputs);
  if (status.ok()) status = ReadFitPlan(run.flags.plan, &plan);
  if (status.ok()) status = MakeDataFileOptions(run, &plan.data_options);
  if (status.ok()) status = MakeStart(run, inputs, &start);
  if (status.ok()) status = MakeFitOptions(run, &options);
  if (status.ok()) status = MakeSeedingOptions(run, &seeding);
  if (!status.ok()) return run.console.Fail(status);
  ObjectiveOptions objective;
  objective.use_bounds = run.flags.bounds;
  std::vector<PreparedStage> stages;
  status = MakeBinOptions(run, &objective.bins);
  if (status.ok()) status = MakeWeightingOptions(run, &objective);
  if (status.ok()) status = PrepareFitPlan(plan, *inputs.model, start, objective, &stages);
  if (!status.ok()) return run.console.Fail(status);
  for (const PreparedStage& stage : stages) {
    WarnOfLoadsInKilonewtons(run, inputs.model->info(), *stage.data);
  }
  std::vector<StageResult> results;
  std::vector<double> values;
  status = RunFitPlan(&stages, start, options, seeding, &results, &values);
  if (!status.ok()) return run.console.Fail(status);
  std::vector<FileContents> files;
  if (results.size() == plan.stages.size() && results.back().fit.converged) {
    status = AddTirOut(run, inputs, values, &files);
    if (!status.ok()) return run.console.Fail(status);
  }
  return PublishPlan(run, inputs, plan, results, std::move(files));
}

}  // namespace

int RunFit(const Run& run) {
  if (!run.flags.plan.empty()) return RunPlan(run);
  Inputs inputs;
  std::vector<bool> free;
  std::unique_ptr<Objective> objective;
  std::vector<double> start;
  FitOptions options;
  SeedingOptions seeding;
  Status status = CheckFormat(run);
  if (status.ok()) status = CheckTirOut(run);
  if (status.ok()) status = CheckFitOutputs(run);
  if (status.ok()) status = LoadInputs(run, &inputs);
  if (status.ok()) status = ParseFreeFlags(run, inputs.model->info(), &free);
  if (status.ok()) status = MakeObjective(run, inputs, free, &objective);
  if (status.ok()) status = DecimateData(run, &inputs, &objective);
  if (status.ok()) status = MakeStart(run, inputs, &start);
  if (status.ok()) status = MakeFitOptions(run, &options);
  if (status.ok()) status = MakeSeedingOptions(run, &seeding);
  if (!status.ok()) return run.console.Fail(status);
  FitSummary fit;
  SeedingSummary seeding_summary;
  status = FitWithSeeding(*objective, start, seeding, options, &seeding_summary, &fit);
  if (!status.ok()) return run.console.Fail(status);
  AddObjectiveNotes(*objective, &inputs);
  // A property file is a product: only a converged fit writes one.
  std::vector<FileContents> files;
  if (fit.converged) status = AddTirOut(run, inputs, fit.parameters, &files);
  StagedFigures figures;
  if (status.ok()) status = AddFitOutputs(run, *objective, nullptr, nullptr, &fit, &files, &figures);
  if (!status.ok()) return run.console.Fail(status);
  const int code =
      Publish(run, MakeReport(inputs, nullptr, &fit, &seeding_summary), std::move(files), &figures);
  if (code == 1) SayTirOutNotWritten(run, "the fit did not converge");
  return code;
}

}  // namespace tirefit::cli
