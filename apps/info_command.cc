#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "commands.h"
#include "flags.h"
#include "pipeline.h"

namespace tirefit::cli {
namespace {

using Json = nlohmann::ordered_json;

struct Constant {
  const char* key;
  double value;
  const char* unit;
};

std::vector<Constant> Constants(const MagicFormulaConstants& k) {
  return {{"FNOMIN", k.fnomin, "N"},        {"UNLOADED_RADIUS", k.unloaded_radius, "m"},
          {"NOMPRES", k.nompres, "Pa"},     {"INFLPRES", k.inflpres, "Pa"},
          {"LONGVL", k.longvl, "m/s"},      {"VXLOW", k.vxlow, "m/s"},
          {"FZMIN", k.fzmin, "N"},          {"FZMAX", k.fzmax, "N"},
          {"KPUMIN", k.kpumin, ""},         {"KPUMAX", k.kpumax, ""},
          {"ALPMIN", k.alpmin, "rad"},      {"ALPMAX", k.alpmax, "rad"},
          {"CAMMIN", k.cammin, "rad"},      {"CAMMAX", k.cammax, "rad"},
          {"PRESMIN", k.presmin, "Pa"},     {"PRESMAX", k.presmax, "Pa"}};
}

// The schema's parameters of `group`, in schema order.
std::vector<int> GroupMembers(const ModelInfo& info, const std::string& group) {
  std::vector<int> members;
  for (int i = 0; i < info.num_parameters(); ++i) {
    if (info.parameters[static_cast<size_t>(i)].group == group) members.push_back(i);
  }
  return members;
}

// The coefficients of the file's version that the file leaves out.
std::vector<std::string> Defaulted(const MagicFormulaFile& tir) {
  const ModelInfo& info = tir.model->info();
  std::vector<std::string> names;
  for (int i = 0; i < info.num_parameters(); ++i) {
    const ParameterInfo& parameter = info.parameters[static_cast<size_t>(i)];
    if (tir.defaulted[static_cast<size_t>(i)] && parameter.used()) names.push_back(parameter.name);
  }
  return names;
}

std::string Shortest(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "absent" : (value > 0 ? "inf" : "-inf");
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", value);
  return buffer;
}

std::string ConsoleText(const MagicFormulaFile& tir) {
  const ModelInfo& info = tir.model->info();
  std::ostringstream out;
  out << tir.file.source() << ": Magic Formula " << MagicFormulaVersionToString(tir.version)
      << " (" << tir.version_source << ")\n\nConstants (SI):\n";
  for (const Constant& c : Constants(tir.constants)) {
    out << "  " << c.key << " = " << Shortest(c.value) << (*c.unit != 0 ? " " : "") << c.unit
        << "\n";
  }
  out << "\nCoefficients by group (* not in the file: the default value):\n";
  for (const std::string& group : info.Groups()) {
    const std::vector<int> members = GroupMembers(info, group);
    out << "  " << group << " (" << members.size() << "):";
    for (int i : members) {
      out << " " << info.parameters[static_cast<size_t>(i)].name << "="
          << Shortest(tir.values[static_cast<size_t>(i)]) << (tir.defaulted[static_cast<size_t>(i)] ? "*" : "");
    }
    out << "\n";
  }
  const std::vector<std::string> defaulted = Defaulted(tir);
  out << "\nNot in the file (" << defaulted.size() << "):";
  for (const std::string& name : defaulted) out << " " << name;
  out << (defaulted.empty() ? " none\n" : "\n");
  out << "Entries tirefit's model does not use (kept as they are when writing): "
      << tir.unused_entries << "\n";
  return out.str();
}

std::string JsonText(const MagicFormulaFile& tir) {
  const ModelInfo& info = tir.model->info();
  Json constants = Json::object();
  for (const Constant& c : Constants(tir.constants)) {
    constants[c.key] = std::isfinite(c.value) ? Json(c.value) : Json(nullptr);
  }
  Json groups = Json::object();
  for (const std::string& group : info.Groups()) {
    Json members = Json::object();
    for (int i : GroupMembers(info, group)) {
      members[info.parameters[static_cast<size_t>(i)].name] = tir.values[static_cast<size_t>(i)];
    }
    groups[group] = members;
  }
  const Json json = {{"file", tir.file.source()},
                     {"model", info.name},
                     {"version", MagicFormulaVersionToString(tir.version)},
                     {"version_source", tir.version_source},
                     {"constants", constants},
                     {"groups", groups},
                     {"defaulted", Defaulted(tir)},
                     {"unused_entries", tir.unused_entries}};
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace

int RunInfo(const Run& run) {
  Status status = CheckFormat(run);
  if (status.ok() && run.flags.tir.empty()) status = Status::InvalidInput("--tir: required (the property file to describe)");
  if (status.ok() && run.flags.format == "csv") status = Status::InvalidInput("--format: info prints console or json");
  Inputs inputs;
  if (status.ok()) status = LoadModel(run, "", &inputs);
  if (!status.ok()) return run.console.Fail(status);
  const std::string text = run.flags.format == "json" ? JsonText(*inputs.tir) : ConsoleText(*inputs.tir);
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace tirefit::cli
