#ifndef TIREFIT_APPS_COMMAND_LINE_H_
#define TIREFIT_APPS_COMMAND_LINE_H_

#include <string>
#include <vector>

#include "tirefit/status.h"

namespace tirefit::cli {
struct Run;
struct Settings;
}  // namespace tirefit::cli

namespace tirefit::cli {

/// A flag a subcommand takes, with what it means there when that differs
/// from the flag's own description (its meaning in most commands).
struct FlagUse {
  FlagUse(const char* name, const char* help = nullptr) : name(name), help(help) {}  // NOLINT
  const char* name;
  const char* help;  ///< nullptr: the flag's own description.
};

/// A subcommand: its name, what it does and which flags it takes.
struct Command {
  const char* name;
  const char* summary;
  const char* usage;
  std::vector<FlagUse> flags;
  int (*run)(const Run& run);
};

/// Sets the gflags of `command` from argv[first..]: "--name=value" (a dash
/// in a name stands for an underscore: --tir-out is --tir_out),
/// "--name value" is not accepted (a value must follow '='), "--flag" and
/// "--noflag" (or "--no-flag") for booleans. Unknown flags, flags of other
/// subcommands, positional arguments and unparsable values give
/// kInvalidInput naming the flag as it was typed. Sets *help (and sets no
/// flag) when --help is among the arguments. When the flags parse, *settings
/// holds their values (Settings::FromFlags) and has passed
/// CheckOutputsAreNotInputs.
Status ParseFlags(const Command& command, int argc, char** argv, int first, bool* help,
                  Settings* settings);

/// Refuses an output that is one of the inputs, the same file however
/// spelt: --json=run.csv with --data=run.csv would replace the data with
/// the report (kInvalidInput naming both flags). ParseFlags checks it of
/// the flags it set.
Status CheckOutputsAreNotInputs(const Command& command, const Settings& flags);

/// The gflag a flag name stands for: "tir-out" is tir_out (a dash in a
/// name is an underscore).
std::string FlagName(std::string spelled);

/// Ok if `command` takes the flag `name` (dashes or underscores), else
/// kInvalidInput "COMMAND: unknown flag --NAME; did you mean ...?".
Status CheckFlagName(const Command& command, const std::string& name);

/// The help text of one subcommand: usage and its flags with defaults.
std::string CommandHelp(const Command& command);

/// Maps a Status to the CLI's exit code: 0 ok, 2 bad input or usage, 1 a
/// numerical failure.
int ExitCode(const Status& status);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_COMMAND_LINE_H_
