#include "command_line.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sys/stat.h>

#include <gflags/gflags.h>

#include "settings.h"

namespace tirefit::cli {
namespace {

// Whether `command` takes the flag `name` (underscores).
bool Takes(const Command& command, std::string_view name) {
  for (const FlagUse& flag : command.flags) {
    if (name == flag.name) return true;
  }
  return false;
}

// The flag `name` (underscores) if `command` takes it.
bool Known(const Command& command, const std::string& name, gflags::CommandLineFlagInfo* info) {
  return Takes(command, name) && gflags::GetCommandLineFlagInfo(name.c_str(), info);
}

Status Usage(const Command& command, const std::string& what) {
  return Status::InvalidInput(std::string(command.name) + ": " + what + " (see tirefit " +
                              command.name + " --help)");
}

// Levenshtein distance of a and b.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// "unknown flag --max-iteration; did you mean --max-iterations?": the
// command's flag nearest to `name` (underscores), when one is near enough
// (at most a third of its letters differ).
Status UnknownFlag(const Command& command, const std::string& typed, const std::string& name) {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const FlagUse& flag : command.flags) {
    const size_t distance = EditDistance(name, flag.name);
    if (distance < best_distance) {
      best_distance = distance;
      best = flag.name;
    }
  }
  std::string hint;
  if (!best.empty() && best_distance <= std::max<size_t>(1, best.size() / 3)) {
    std::replace(best.begin(), best.end(), '_', '-');
    hint = "; did you mean --" + best + "?";
  }
  return Usage(command, "unknown flag " + typed + hint);
}

// Resolves one "--NAME[=VALUE]" argument to the gflag it sets and the value.
// Messages name the flag as `argument` spells it.
Status ResolveFlag(const Command& command, const std::string& argument, std::string* name,
                   std::string* value, gflags::CommandLineFlagInfo* info) {
  const size_t equals = argument.find('=');
  const std::string typed = argument.substr(0, equals);  // "--tir-out", as written
  *name = FlagName(typed.substr(2));
  const bool known = Known(command, *name, info);
  if (equals != std::string::npos) {
    *value = argument.substr(equals + 1);
    return known ? Status::Ok() : UnknownFlag(command, typed, *name);
  }
  if (known && info->type == "bool") {
    *value = "true";
    return Status::Ok();
  }
  // --noflag and --no-flag negate a boolean flag.
  std::string negated = name->rfind("no", 0) == 0 ? name->substr(2) : "";
  if (!negated.empty() && negated[0] == '_') negated.erase(0, 1);
  if (!negated.empty() && Known(command, negated, info) && info->type == "bool") {
    *name = negated;
    *value = "false";
    return Status::Ok();
  }
  if (known) return Usage(command, "flag " + typed + " needs a value: " + typed + "=VALUE");
  return UnknownFlag(command, typed, *name);
}

// Flags that name a file the command reads, and a file it writes.
constexpr FileSetting kInputFlags[] = {{"data", &Settings::data},
                                      {"tir", &Settings::tir},
                                      {"plan", &Settings::plan},
                                      {"rig_run", &Settings::rig_run},
                                      {"manifest", &Settings::manifest}};
constexpr FileSetting kOutputFlags[] = {{"json", &Settings::json},
                                       {"out", &Settings::out},
                                       {"residuals", &Settings::residuals},
                                       {"tir_out", &Settings::tir_out},
                                       {"summary", &Settings::summary}};

// The file `flag` names in `flags`, "" when `command` takes no such flag,
// it is unset or it is standard input or output ("-").
std::string FileOf(const Command& command, const Settings& flags, const FileSetting& flag) {
  const std::string& value = flags.*flag.value;
  if (value.empty() || value == "-") return "";  // most are unset: no search of the flags
  return Takes(command, flag.flag) ? value : "";
}

std::string Dashed(std::string name) {
  std::replace(name.begin(), name.end(), '_', '-');
  return "--" + name;
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat first, second;
  return stat(a.c_str(), &first) == 0 && stat(b.c_str(), &second) == 0 &&
         first.st_dev == second.st_dev && first.st_ino == second.st_ino;
}

}  // namespace

std::string FlagName(std::string spelled) {
  std::replace(spelled.begin(), spelled.end(), '-', '_');
  return spelled;
}

Status CheckFlagName(const Command& command, const std::string& name) {
  const std::string underscored = FlagName(name);
  gflags::CommandLineFlagInfo info;
  return Known(command, underscored, &info) ? Status::Ok()
                                            : UnknownFlag(command, "--" + name, underscored);
}

Status ParseFlags(const Command& command, int argc, char** argv, int first, bool* help,
                  Settings* settings) {
  *help = false;
  for (int i = first; i < argc; ++i) {
    const std::string argument = argv[i];
    *help = *help || argument == "--help" || argument == "-h" || argument == "-help";
  }
  if (*help) return Status::Ok();  // --help wins over anything else on the line
  for (int i = first; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument.rfind("--", 0) != 0 || argument.size() == 2) {
      return Usage(command, "unexpected argument '" + argument + "'");
    }
    std::string name, value;
    gflags::CommandLineFlagInfo info;
    Status status = ResolveFlag(command, argument, &name, &value, &info);
    if (!status.ok()) return status;
    if (value.empty() && info.type == "string") {
      // "--data=" would quietly mean the default; say so instead.
      return Usage(command, "flag " + argument + " has an empty value (give one, or leave the flag "
                            "out for its default)");
    }
    if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
      const std::string typed = argument.substr(0, argument.find('='));
      return Usage(command,
                   "invalid value '" + value + "' for " + typed + " (type " + info.type + ")");
    }
  }
  *settings = Settings::FromFlags();
  return CheckOutputsAreNotInputs(command, *settings);
}

Status CheckOutputsAreNotInputs(const Command& command, const Settings& flags) {
  std::vector<std::pair<const FileSetting*, std::string>> reads;
  for (const FileSetting& input : kInputFlags) {
    std::string read = FileOf(command, flags, input);
    if (!read.empty()) reads.emplace_back(&input, std::move(read));
  }
  for (const FileSetting& output : kOutputFlags) {
    const std::string written = FileOf(command, flags, output);
    if (written.empty()) continue;
    for (const auto& [input, read] : reads) {
      if (SameFile(written, read)) {
        return Usage(command, Dashed(output.flag) + "=" + written + " is the file " +
                                  Dashed(input->flag) + " reads; it would be overwritten");
      }
    }
  }
  return Status::Ok();
}

std::string CommandHelp(const Command& command) {
  std::ostringstream out;
  out << "usage: " << command.usage << "\n\n" << command.summary << "\n\nflags:\n";
  for (const FlagUse& flag : command.flags) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(flag.name, &info)) continue;
    const std::string help = flag.help != nullptr ? flag.help : info.description;
    out << "  --" << info.name << " (" << help << ")\n      type: " << info.type;
    if (!info.default_value.empty()) out << "  default: " << info.default_value;
    out << "\n";
  }
  return out.str();
}

int ExitCode(const Status& status) {
  switch (status.code()) {
    case StatusCode::kOk:
      return 0;
    case StatusCode::kInvalidInput:
    case StatusCode::kIoError:
      return 2;
    case StatusCode::kNumericalFailure:
      return 1;
  }
  return 1;
}

}  // namespace tirefit::cli
