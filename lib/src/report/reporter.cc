#include "tirefit/report/reporter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tirefit/data/row_groups.h"
#include "util/numbers.h"

namespace tirefit {
namespace {

using Json = nlohmann::ordered_json;

// Models with more parameters than this show only the free (or searched)
// ones; the small ones show every parameter, fixed ones marked.
constexpr int kShowAllParameters = 20;

std::string Printf(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// A χ² (or any sum) for people: "not finite" instead of nan or inf.
std::string Finite(const char* format, double value) {
  return std::isfinite(value) ? Printf(format, value) : "not finite";
}

// R² for people: "n/a" where it is undefined (the measured values are all
// equal).
std::string RSquared(double r2) { return std::isfinite(r2) ? Printf("%.6g", r2) : "n/a"; }

// "N^2", "(N*m)^2": a unit squared, a compound one in parentheses.
std::string Squared(const std::string& unit) {
  return unit.find_first_of("*/") == std::string::npos ? unit + "^2" : "(" + unit + ")^2";
}

// The channels a report shows: the fit's, else the grid's.
const std::vector<ChannelStats>& ReportChannels(const RunReport& report) {
  return report.fit != nullptr ? report.fit->channels : report.grid->channels;
}

}  // namespace

std::vector<int> ReportedParameters(const RunReport& report) {
  const ModelInfo& model = *report.model;
  std::vector<bool> shown(static_cast<size_t>(model.num_parameters()),
                          model.num_parameters() <= kShowAllParameters);
  if (report.fit != nullptr) {
    for (int i : report.fit->FreeIndices()) shown[static_cast<size_t>(i)] = true;
    for (const Unidentifiable& u : report.fit->unidentifiable) shown[static_cast<size_t>(u.parameter)] = true;
  }
  if (report.grid != nullptr) {
    for (int i : report.grid->searched) shown[static_cast<size_t>(i)] = true;
  }
  std::vector<int> indices;
  for (int i = 0; i < model.num_parameters(); ++i) {
    if (shown[static_cast<size_t>(i)] && model.parameters[static_cast<size_t>(i)].used()) {
      indices.push_back(i);
    }
  }
  return indices;
}

namespace {

// The unit of the fitted quantity: the channel's when one is fitted.
std::string ObjectiveUnit(const RunReport& report) {
  const std::vector<ChannelStats>& channels = ReportChannels(report);
  if (channels.size() == 1) return channels[0].unit;
  return "scaled";
}

bool IndicesInRange(const std::vector<int>& indices, size_t size) {
  return std::all_of(indices.begin(), indices.end(),
                     [size](int i) { return i >= 0 && static_cast<size_t>(i) < size; });
}

bool IsHeld(const FitSummary& fit, int parameter) { return !fit.free[static_cast<size_t>(parameter)]; }

bool IsUnidentifiable(const FitSummary& fit, int parameter) {
  return std::any_of(fit.unidentifiable.begin(), fit.unidentifiable.end(),
                     [parameter](const Unidentifiable& u) { return u.parameter == parameter; });
}

// A fitted parameter's value with its standard error, or why it has none.
std::string FittedValue(const FitSummary& fit, int parameter) {
  const size_t p = static_cast<size_t>(parameter);
  const std::string value = Printf("%.10g", fit.parameters[p]);
  // Freed by the caller but held for want of sensitivity, or fixed by it.
  if (IsHeld(fit, parameter)) {
    return value + (IsUnidentifiable(fit, parameter) ? " (held: no sensitivity)" : " (fixed)");
  }
  if (fit.standard_errors.empty()) return value;
  const double error = fit.standard_errors[p];
  return value + (std::isnan(error) ? " (not identifiable)" : " +/- " + Printf("%.3g", error));
}

}  // namespace

std::vector<std::string> ReportWarnings(const RunReport& report) {
  const ModelInfo& model = *report.model;
  std::vector<std::string> warnings;
  if (report.grid != nullptr) {
    for (int axis : report.grid->axes_at_edge) {
      const int parameter = report.grid->searched[static_cast<size_t>(axis)];
      warnings.push_back("the grid's best cell lies on its edge in " +
                         model.parameters[static_cast<size_t>(parameter)].name + " = " +
                         FormatShortest(report.grid->parameters[static_cast<size_t>(parameter)]) +
                         ": the optimum may lie outside the grid");
    }
  }
  if (report.fit != nullptr) {
    const FitSummary& fit = *report.fit;
    for (int i : fit.FreeIndices()) {
      const ParameterInfo& p = model.parameters[static_cast<size_t>(i)];
      const double value = fit.parameters[static_cast<size_t>(i)];
      if (value == p.lower || value == p.upper) {
        warnings.push_back(p.name + " ended on its bound " + FormatShortest(value) +
                           ": the optimum may lie beyond it");
      }
    }
    for (const ChannelStats& channel : fit.channels) {
      if (channel.stats.r2 < 0.1) {
        warnings.push_back("the fit explains almost nothing of " + channel.name + " (R^2 = " +
                           Printf("%.3g", channel.stats.r2) + ")");
      }
    }
  }
  for (const ChannelStats& channel : ReportChannels(report)) {
    if (std::isnan(channel.stats.r2)) {
      warnings.push_back("every measured value of " + channel.name +
                         " is the same: R^2 is undefined");
    }
  }
  return warnings;
}

namespace {

Json ParametersJson(const ModelInfo& model, const std::vector<int>& shown,
                    const std::vector<double>& values) {
  Json params = Json::object();
  for (int i : shown) params[model.parameters[static_cast<size_t>(i)].name] = values[static_cast<size_t>(i)];
  return params;
}

void AddStats(const ResidualStats& stats, Json* json) {
  (*json)["chi2"] = stats.chi2;
  (*json)["rms"] = stats.rms;
  (*json)["max_abs_error"] = stats.max_abs_error;
  (*json)["max_percent_error_near_peak"] = stats.max_percent_error_near_peak;
  (*json)["r2"] = stats.r2;
}

// {"fy": {"unit", "chi2", ..., "groups": [{"fz": .., "gamma": .., "rows", ...}]}}
Json ChannelsJson(const std::vector<ChannelStats>& channels) {
  Json json = Json::object();
  for (const ChannelStats& channel : channels) {
    const std::vector<std::string>& keys = channel.group_keys;
    Json entry = {{"unit", channel.unit}};
    AddStats(channel.stats, &entry);
    Json groups = Json::array();
    for (const GroupStats& group : channel.groups) {
      Json g = Json::object();
      for (size_t k = 0; k < keys.size(); ++k) g[keys[k]] = group.key[k];
      g["rows"] = group.rows;
      g["sweeps"] = group.sweeps;
      AddStats(group.stats, &g);
      groups.push_back(g);
    }
    entry["groups"] = groups;
    json[channel.name] = entry;
  }
  return json;
}

Json GridJson(const RunReport& report) {
  const ModelInfo& model = *report.model;
  const GridSearchSummary& grid = *report.grid;
  const std::vector<int> shown = ReportedParameters(report);
  Json trace = Json::array();
  for (const GridImprovement& step : grid.trace) {
    trace.push_back({{"chi2", step.chi2}, {"params", ParametersJson(model, grid.searched.size() < shown.size() ? grid.searched : shown, step.parameters)}});
  }
  Json json = {{"params", ParametersJson(model, shown, grid.parameters)}};
  AddStats(grid.stats, &json);
  json["cells"] = grid.cells;
  json["evaluations"] = grid.evaluations;
  json["non_finite_cells"] = grid.non_finite_cells;
  json["threads"] = grid.num_threads;
  json["seconds"] = grid.seconds;
  json["trace"] = trace;
  json["channels"] = ChannelsJson(grid.channels);
  return json;
}

Json SeedingJson(const SeedingSummary& seeding) {
  Json candidates = Json::array();
  for (const SeedCandidate& candidate : seeding.candidates) {
    candidates.push_back({{"name", candidate.name},
                          {"start_chi2", candidate.start_chi2},
                          {"chi2", candidate.chi2},
                          {"iterations", candidate.iterations},
                          {"converged", candidate.converged}});
  }
  return {{"mode", SeedingToString(seeding.seeding)},
          {"subsample_rows", seeding.subsample_rows},
          {"candidates", candidates},
          {"winner", seeding.winner >= 0 ? Json(seeding.candidates[static_cast<size_t>(seeding.winner)].name)
                                         : Json(nullptr)},
          {"seconds", seeding.seconds}};
}

// "loss": {kind, scale, layout, downweighted, robust_cost, solves} and
// "weights": {column, bins, channels} of a fit (null scale and layout without
// a loss, null column without a weight column).
void AddWeightingJson(const FitWeighting& weighting, Json* json) {
  const LossOptions& loss = weighting.loss;
  (*json)["loss"] = {{"kind", LossKindToString(loss.kind)},
                     {"scale", loss.robust() ? Json(loss.scale) : Json(nullptr)},
                     {"layout", loss.robust() ? Json(RobustLayoutToString(loss.layout)) : Json(nullptr)},
                     {"downweighted", weighting.downweighted},
                     {"robust_cost", weighting.robust_cost},
                     {"solves", weighting.solves}};
  Json channels = Json::object();
  for (const auto& [name, weight] : weighting.channel_weights) channels[name] = weight;
  (*json)["weights"] = {
      {"column", weighting.weight_column.empty() ? Json(nullptr) : Json(weighting.weight_column)},
      {"bins", BinWeightingToString(weighting.bin_weighting)},
      {"channels", channels}};
}

// What a fit's loss and weights were, for the console; "" for a plain
// least-squares fit of unweighted rows.
std::string DescribeWeighting(const FitWeighting& weighting, int64_t rows) {
  std::string text;
  const LossOptions& loss = weighting.loss;
  if (loss.robust()) {
    text += "Loss: " + std::string(LossKindToString(loss.kind)) + ", scale " +
            FormatShortest(loss.scale) + " (" + RobustLayoutToString(loss.layout) + ", " +
            std::to_string(weighting.solves) + (weighting.solves == 1 ? " solve" : " solves") +
            "): " + std::to_string(weighting.downweighted) + " of " + std::to_string(rows) +
            " rows beyond the scale, down-weighted; robust cost " +
            Printf("%.6g", weighting.robust_cost) + " (chi-square is the least-squares sum)\n";
  }
  std::string weights;
  if (!weighting.weight_column.empty()) weights += "column " + weighting.weight_column;
  if (weighting.bin_weighting != BinWeighting::kNone) {
    weights += std::string(weights.empty() ? "" : ", ") + "bins " +
               BinWeightingToString(weighting.bin_weighting);
  }
  for (const auto& [name, weight] : weighting.channel_weights) {
    weights += std::string(weights.empty() ? "" : ", ") + name + " x" + FormatShortest(weight);
  }
  if (!weights.empty()) text += "Weights: " + weights + " (row weights normalised to mean 1)\n";
  return text;
}

Json FitJson(const RunReport& report) {
  const ModelInfo& model = *report.model;
  const FitSummary& fit = *report.fit;
  const std::vector<int> shown = ReportedParameters(report);
  Json json = {{"params", ParametersJson(model, shown, fit.parameters)}};
  AddStats(fit.stats, &json);
  json["initial_chi2"] = fit.initial_chi2;
  json["iterations"] = fit.iterations;
  json["converged"] = fit.converged;
  json["termination"] = fit.termination;
  json["message"] = fit.message;
  json["free_parameters"] = fit.num_free_parameters;
  json["seconds"] = fit.seconds;
  if (!fit.standard_errors.empty()) {
    Json errors = Json::object();
    for (int i : fit.FreeIndices()) {
      errors[model.parameters[static_cast<size_t>(i)].name] = fit.standard_errors[static_cast<size_t>(i)];
    }
    json["standard_errors"] = errors;
    const std::vector<int> free = fit.FreeIndices();
    const size_t k = free.size();
    Json names = Json::array();
    for (int i : free) names.push_back(model.parameters[static_cast<size_t>(i)].name);
    Json matrix = Json::array();
    for (size_t a = 0; a < k; ++a) {
      matrix.push_back(std::vector<double>(fit.correlation.begin() + static_cast<std::ptrdiff_t>(a * k),
                                           fit.correlation.begin() + static_cast<std::ptrdiff_t>((a + 1) * k)));
    }
    json["correlation"] = {{"names", names}, {"matrix", matrix}};
  }
  if (!fit.uncertainty_note.empty()) json["uncertainty_note"] = fit.uncertainty_note;
  Json unidentifiable = Json::array();
  for (const Unidentifiable& u : fit.unidentifiable) {
    unidentifiable.push_back({{"name", model.parameters[static_cast<size_t>(u.parameter)].name},
                              {"reason", u.reason}});
  }
  json["unidentifiable"] = unidentifiable;
  json["channels"] = ChannelsJson(fit.channels);
  AddWeightingJson(fit.weighting, &json);
  if (report.seeding != nullptr) json["seeding"] = SeedingJson(*report.seeding);
  return json;
}

// One row of the side-by-side table: a label and its text for each half.
struct Row {
  std::string label;
  std::string grid;
  std::string fit;
};

std::vector<Row> Rows(const RunReport& report) {
  const ModelInfo& model = *report.model;
  const GridSearchSummary* grid = report.grid;
  const FitSummary* fit = report.fit;
  std::vector<Row> rows;
  auto add = [&](const std::string& label, const std::function<std::string()>& grid_text,
                 const std::function<std::string()>& fit_text) {
    rows.push_back({label, grid ? grid_text() : "", fit ? fit_text() : ""});
  };
  for (int i : ReportedParameters(report)) {
    const size_t p = static_cast<size_t>(i);
    add(model.parameters[p].name, [&] { return FormatShortest(grid->parameters[p]); },
        [&] { return FittedValue(*fit, i); });
  }
  const std::string unit = ObjectiveUnit(report);
  add("chi-square [" + Squared(unit) + "]", [&] { return Printf("%.6g", grid->chi2); },
      [&] { return Printf("%.6g", fit->chi2); });
  add("RMS error [" + unit + "]", [&] { return Printf("%.4g", grid->stats.rms); },
      [&] { return Printf("%.4g", fit->stats.rms); });
  add("max |error| [" + unit + "]", [&] { return Printf("%.4g", grid->stats.max_abs_error); },
      [&] { return Printf("%.4g", fit->stats.max_abs_error); });
  add("max % error near peak",
      [&] { return Printf("%.3g", grid->stats.max_percent_error_near_peak); },
      [&] { return Printf("%.3g", fit->stats.max_percent_error_near_peak); });
  add("R^2", [&] { return RSquared(grid->stats.r2); }, [&] { return RSquared(fit->stats.r2); });
  add("cells / iterations", [&] { return std::to_string(grid->cells); },
      [&] { return std::to_string(fit->iterations); });
  add("model evaluations", [&] { return std::to_string(grid->evaluations); },
      [&] { return std::string("-"); });
  add("converged", [&] { return std::string("-"); },
      [&] { return std::string(fit->converged ? "yes" : "no") + " (" + fit->termination + ")"; });
  add("wall time [s]", [&] { return Printf("%.3g", grid->seconds); },
      [&] { return Printf("%.3g", fit->seconds); });
  return rows;
}

std::string Pad(const std::string& text, size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

// `line` without its trailing blanks, and a newline.
std::string Line(std::string line) {
  line.erase(line.find_last_not_of(' ') + 1);
  return line + "\n";
}

void PrintChannels(const std::vector<ChannelStats>& channels, std::ostream& out) {
  out << "\nPer channel (unscaled):\n";
  for (const ChannelStats& channel : channels) {
    out << "  " << channel.name << ": RMS " << Printf("%.4g", channel.stats.rms) << " "
        << channel.unit << ", max |error| " << Printf("%.4g", channel.stats.max_abs_error) << " "
        << channel.unit << ", R^2 " << RSquared(channel.stats.r2) << "\n";
    if (channel.groups.size() < 2) continue;
    for (const GroupStats& group : channel.groups) {
      out << "    " << Pad(ConditionLabel(channel.group_keys, group.key), 34) << Pad(std::to_string(group.rows) + " rows", 11)
          << "RMS " << Pad(Printf("%.4g", group.stats.rms), 10) << "max "
          << Pad(Printf("%.4g", group.stats.max_abs_error), 10) << "R^2 "
          << RSquared(group.stats.r2) << "\n";
    }
  }
}

void PrintSeeding(const SeedingSummary& seeding, std::ostream& out) {
  out << "\nSeeding (" << seeding.candidates.size()
      << (seeding.candidates.size() == 1 ? " candidate start" : " candidate starts") << ", each fitted on "
      << seeding.subsample_rows << " rows):\n";
  for (size_t i = 0; i < seeding.candidates.size(); ++i) {
    const SeedCandidate& c = seeding.candidates[i];
    out << "  " << (static_cast<int>(i) == seeding.winner ? "* " : "  ") << Pad(c.name, 12)
        << "chi2 " << Pad(Finite("%.6g", c.start_chi2), 12) << "-> " << Pad(Finite("%.6g", c.chi2), 12)
        << c.iterations << " iterations" << (c.converged ? "" : " (not converged)") << "\n";
  }
}

bool ShowsChannels(const RunReport& report) {
  return report.model->num_channels() > 1 || report.model->channels[0].name != "y";
}

}  // namespace

Status CheckRunReport(const RunReport& report) {
  if (report.model == nullptr) return Status::InvalidInput("report: no model");
  if (report.grid == nullptr && report.fit == nullptr) {
    return Status::InvalidInput("report: neither a grid search nor a fit");
  }
  const size_t n = report.model->parameters.size();
  if (report.model->channels.empty()) return Status::InvalidInput("report: the model has no channel");
  if (const GridSearchSummary* grid = report.grid) {
    bool ok = grid->parameters.size() == n && IndicesInRange(grid->searched, n) &&
              IndicesInRange(grid->axes_at_edge, grid->searched.size());  // positions in searched
    for (const GridImprovement& step : grid->trace) ok = ok && step.parameters.size() == n;
    if (!ok) return Status::InvalidInput("report: the grid summary does not match " + report.model->name);
  }
  if (const FitSummary* fit = report.fit) {
    const size_t k = static_cast<size_t>(std::count(fit->free.begin(), fit->free.end(), true));
    std::vector<int> flagged;
    for (const Unidentifiable& u : fit->unidentifiable) flagged.push_back(u.parameter);
    const bool ok = fit->parameters.size() == n && fit->free.size() == n &&
                    (fit->standard_errors.empty() || fit->standard_errors.size() == n) &&
                    (fit->correlation.empty() || fit->correlation.size() == k * k) &&
                    (fit->correlation.empty() || !fit->standard_errors.empty()) &&
                    IndicesInRange(flagged, n);
    if (!ok) return Status::InvalidInput("report: the fit summary does not match " + report.model->name);
  }
  if (const SeedingSummary* seeding = report.seeding) {
    if (seeding->winner >= static_cast<int>(seeding->candidates.size())) {
      return Status::InvalidInput("report: the seeding winner is not a candidate");
    }
  }
  return Status::Ok();
}

std::string ConsoleReporter::Format(const RunReport& report) const {
  if (!CheckRunReport(report).ok()) return "";
  const ModelInfo& model = *report.model;
  std::ostringstream out;
  out << model.name << " on " << report.data_path << " (" << report.rows << " rows)";
  if (!report.model_source.empty()) out << ", coefficients from " << report.model_source;
  out << "\ndata: " << DescribeReading(report.reading);
  out << "\n\n"
      << Line(Pad("", 26) + (report.grid ? Pad("grid (archaeological)", 24) : "") +
              (!report.fit ? "" : report.grid ? "Ceres (from the grid's best cell)" : "Ceres fit"));
  for (const Row& row : Rows(report)) {
    out << Line("  " + Pad(row.label, 24) + (report.grid ? Pad(row.grid, 24) : "") + row.fit);
  }
  if (report.grid) {
    out << "\nGrid improvements in loop order (chi2";
    for (int i : report.grid->searched) out << ", " << model.parameters[static_cast<size_t>(i)].name;
    out << "):\n";
    for (const GridImprovement& step : report.grid->trace) {
      out << "  {" << Printf("%.6g", step.chi2);
      for (int i : report.grid->searched) out << ", " << FormatShortest(step.parameters[static_cast<size_t>(i)]);
      out << "}\n";
    }
  }
  if (report.grid && report.fit) {
    const double drop = report.grid->chi2 - report.fit->chi2;
    const std::string unit = ObjectiveUnit(report);
    const LossOptions& loss = report.fit->weighting.loss;
    if (loss.robust()) {
      // The grid searched chi-square, the fit the robust cost: a robust
      // optimum's chi-square lies above the least-squares one by design.
      out << "\nCeres minimised the " << LossKindToString(loss.kind)
          << " cost, not chi-square: its chi-square differs from the grid's best cell by "
          << Printf("%.6g", -drop) << " " << Squared(unit) << ".\n";
    } else if (report.grid->chi2 > 0.0) {
      char line[200];
      std::snprintf(line, sizeof(line),
                    "\nCeres lowers chi-square by %.6g %s (%.3f %% of the grid's best cell).\n",
                    drop, Squared(unit).c_str(), 100.0 * drop / report.grid->chi2);
      out << line;
    } else {
      out << "\nThe grid's best cell fits the data exactly (chi-square 0).\n";
    }
  }
  if (ShowsChannels(report)) {
    PrintChannels(report.fit != nullptr ? report.fit->channels : report.grid->channels, out);
  }
  if (report.fit != nullptr && !report.fit->unidentifiable.empty()) {
    out << "\nNot identifiable from these data:\n";
    for (const Unidentifiable& u : report.fit->unidentifiable) {
      out << "  " << model.parameters[static_cast<size_t>(u.parameter)].name << ": " << u.reason << "\n";
    }
  }
  if (report.fit != nullptr && !report.fit->uncertainty_note.empty()) {
    out << "\nNo standard errors: " << report.fit->uncertainty_note << "\n";
  }
  if (report.fit != nullptr) {
    const std::string weighting = DescribeWeighting(report.fit->weighting, report.fit->num_rows);
    if (!weighting.empty()) out << "\n" << weighting;
  }
  if (report.seeding != nullptr && !report.seeding->candidates.empty()) PrintSeeding(*report.seeding, out);
  for (const std::string& note : report.notes) out << "\nNote: " << note;
  if (!report.notes.empty()) out << "\n";
  for (const std::string& warning : ReportWarnings(report)) out << "\nWarning: " << warning << "\n";
  return out.str();
}

std::string JsonReporter::Format(const RunReport& report) const {
  if (!CheckRunReport(report).ok()) return "";
  Json units = Json::object();
  for (const auto& [column, unit] : report.reading.units) units[column] = unit;
  Json json = {{"model", report.model->name},
               {"data",
                {{"path", report.data_path},
                 {"rows", report.rows},
                 {"format", report.reading.format},
                 {"axes", AxesToString(report.reading.axes)},
                 {"units", units}}}};
  if (!report.model_source.empty()) json["model_source"] = report.model_source;
  if (report.grid && report.fit) {
    json["grid"] = GridJson(report);
    json["fit"] = FitJson(report);
  } else {
    const Json half = report.grid ? GridJson(report) : FitJson(report);
    for (const auto& item : half.items()) json[item.key()] = item.value();
  }
  json["notes"] = report.notes;
  json["warnings"] = ReportWarnings(report);
  // A path need not be UTF-8; JSON must be. Invalid bytes become U+FFFD
  // instead of an exception.
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string CsvReporter::Format(const RunReport& report) const {
  if (!CheckRunReport(report).ok()) return "";
  const ModelInfo& model = *report.model;
  const GridSearchSummary* grid = report.grid;
  const FitSummary* fit = report.fit;
  std::ostringstream out;
  out << "quantity" << (grid ? ",grid" : "") << (fit ? ",fit" : "") << "\n";
  // A number in the shortest form that reads back exactly; "" where absent.
  auto number = [](double value) { return std::isfinite(value) ? FormatShortest(value) : std::string(); };
  // A line with no value in any column is left out.
  auto line = [&](const std::string& label, const std::function<std::string()>& grid_value,
                  const std::function<std::string()>& fit_value) {
    const std::string grid_cell = grid ? grid_value() : "";
    const std::string fit_cell = fit ? fit_value() : "";
    if (grid_cell.empty() && fit_cell.empty()) return;
    out << label << (grid ? "," + grid_cell : "") << (fit ? "," + fit_cell : "") << "\n";
  };
  const auto none = [] { return std::string(); };
  const std::vector<int> shown = ReportedParameters(report);
  for (int i : shown) {
    const size_t p = static_cast<size_t>(i);
    line(model.parameters[p].name, [&] { return number(grid->parameters[p]); },
         [&] { return number(fit->parameters[p]); });
  }
  if (fit && !fit->standard_errors.empty()) {
    for (int i : shown) {
      const size_t p = static_cast<size_t>(i);
      line("stderr_" + model.parameters[p].name, none, [&] { return number(fit->standard_errors[p]); });
    }
  }
  line("chi2", [&] { return number(grid->chi2); }, [&] { return number(fit->chi2); });
  line("rms", [&] { return number(grid->stats.rms); }, [&] { return number(fit->stats.rms); });
  line("max_abs_error", [&] { return number(grid->stats.max_abs_error); },
       [&] { return number(fit->stats.max_abs_error); });
  line("max_percent_error_near_peak", [&] { return number(grid->stats.max_percent_error_near_peak); },
       [&] { return number(fit->stats.max_percent_error_near_peak); });
  line("r2", [&] { return number(grid->stats.r2); }, [&] { return number(fit->stats.r2); });
  line("cells", [&] { return std::to_string(grid->cells); }, none);
  line("evaluations", [&] { return std::to_string(grid->evaluations); }, none);
  line("iterations", none, [&] { return std::to_string(fit->iterations); });
  line("converged", none, [&] { return std::string(fit->converged ? "1" : "0"); });
  line("seconds", [&] { return number(grid->seconds); }, [&] { return number(fit->seconds); });
  return out.str();
}

std::unique_ptr<Reporter> MakeReporter(const std::string& format) {
  if (format == "console") return std::make_unique<ConsoleReporter>();
  if (format == "json") return std::make_unique<JsonReporter>();
  if (format == "csv") return std::make_unique<CsvReporter>();
  return nullptr;
}

}  // namespace tirefit
