#include "fit_outputs.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>

#include "flags.h"
#include "tirefit/report/plot_data.h"
#include "tirefit/report/residual_table.h"

namespace tirefit::cli {
namespace {

// Model evaluations a default χ² map may take (cells × rows): 61 x 61
// cells (at most) on Beckman's 336 rows, 21 x 21 on a million.
constexpr double kMapEvaluations = 2e7;

// The default axis of `parameter`: the grid's axis if it searched the
// parameter, else ±25 % about the first mark's value (±0.25 about 0),
// widened to hold every mark with a margin of a tenth, in `values` values.
GridAxis DefaultAxis(int parameter, const GridSearchOptions* grid,
                     const std::vector<MarkedPoint>& marks, int64_t values) {
  const size_t p = static_cast<size_t>(parameter);
  const double half = 0.25 * std::max(std::abs(marks.front().params[p]), 1.0);
  double lo = marks.front().params[p] - half;
  double hi = marks.front().params[p] + half;
  for (const GridAxis& axis : grid != nullptr ? grid->axes : std::vector<GridAxis>()) {
    if (axis.parameter != parameter) continue;
    lo = axis.range.lo;
    hi = axis.range.value(axis.range.size() - 1);
  }
  double outside = 0.0;
  for (const MarkedPoint& mark : marks) {
    outside = std::max({outside, lo - mark.params[p], mark.params[p] - hi});
  }
  if (outside > 0.0 || hi == lo) {
    const double margin = hi > lo ? 0.1 * (hi - lo) : half;
    for (const MarkedPoint& mark : marks) {
      lo = std::min(lo, mark.params[p] - margin);
      hi = std::max(hi, mark.params[p] + margin);
    }
  }
  return {parameter, Range{lo, hi, (hi - lo) / static_cast<double>(values - 1)}};
}

// The map's axes from --contour: "X,Y" (default ranges) or
// "X=lo:hi:step,Y=lo:hi:step"; none without --contour for a model other
// than the Magic Trick.
Status ContourAxes(const Run& run, const Objective& objective, const GridSearchOptions* grid,
                   const std::vector<MarkedPoint>& marks, std::vector<GridAxis>* axes) {
  const ModelInfo& model = objective.info();
  std::string spec = run.flags.contour;
  if (spec.empty() && model.FindParameter("A") >= 0 && model.FindParameter("P") >= 0 &&
      model.name.rfind("magic-trick", 0) == 0) {
    spec = "A,P";
  }
  axes->clear();
  if (spec.empty()) return Status::Ok();
  if (spec.find('=') != std::string::npos) {
    Status status = ParseGridAxes(spec, "--contour", model, axes);
    if (!status.ok()) return status;
  } else {
    const int64_t rows = std::max<int64_t>(1, objective.num_rows());
    const int64_t values = std::clamp<int64_t>(
        static_cast<int64_t>(std::sqrt(kMapEvaluations / static_cast<double>(rows))), 21, 61);
    for (const std::string& name : SplitCommaList(spec)) {
      const int parameter = model.FindParameter(name);
      if (parameter < 0 || !model.parameters[static_cast<size_t>(parameter)].used()) {
        return Status::InvalidInput("--contour: unknown parameter '" + name + "' (parameters: " +
                                    model.ParameterList() + ")");
      }
      axes->push_back(DefaultAxis(parameter, grid, marks, values));
    }
  }
  if (axes->size() != 2 || (*axes)[0].parameter == (*axes)[1].parameter) {
    return Status::InvalidInput("--contour: '" + spec + "': two different parameters, X,Y or "
                                "X=lo:hi:step,Y=lo:hi:step");
  }
  return Status::Ok();
}

}  // namespace

Status CheckFitOutputs(const Run& run) {
  if (!run.flags.contour.empty() && run.flags.plot.empty()) {
    return Status::InvalidInput("--contour: needs --plot (the directory the map is drawn into)");
  }
  if (run.flags.plot.empty()) return Status::Ok();
  struct stat info;
  if (stat(run.flags.plot.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    return Status::InvalidInput("--plot: " + run.flags.plot + ": not a directory");
  }
  return Status::Ok();
}

Status AddFitOutputs(const Run& run, const Objective& objective, const GridSearchOptions* grid_options,
                     const GridSearchSummary* grid, const FitSummary* fit, std::vector<FileContents>* files,
                     StagedFigures* figures) {
  const std::vector<double>& params = fit != nullptr ? fit->parameters : grid->parameters;
  if (!run.flags.residuals.empty()) {
    std::string csv;
    Status status = FormatResidualTable(objective, params, &csv);
    if (!status.ok()) return status;
    files->push_back({run.flags.residuals, std::move(csv)});
  }
  if (run.flags.plot.empty()) return Status::Ok();
  FigureInputs inputs;
  inputs.objective = &objective;
  inputs.params = params;
  inputs.fit_label = fit != nullptr ? "Ceres fit" : "grid's best cell";
  if (fit != nullptr) inputs.marks.push_back({"Ceres optimum", fit->parameters});
  if (grid != nullptr) inputs.marks.push_back({"grid's best cell", grid->parameters});
  std::vector<GridAxis> axes;
  Status status = ContourAxes(run, objective, grid_options, inputs.marks, &axes);
  if (!status.ok()) return status;
  ChiSquareLandscape landscape;
  if (!axes.empty()) {
    status = MapChiSquare(objective, params, axes[0], axes[1], run.flags.threads, &landscape);
    if (!status.ok()) return Status(status.code(), "--contour: " + status.message());
    inputs.landscape = &landscape;
  }
  status = RenderFigures(inputs, PlotOptions(), run.flags.plot, figures);
  if (!status.ok()) return Status(status.code(), "--plot: " + status.message());
  return Status::Ok();
}

}  // namespace tirefit::cli
