#ifndef TIREFIT_APPS_COMMANDS_H_
#define TIREFIT_APPS_COMMANDS_H_

#include <string>

#include "command_line.h"
#include "run.h"

namespace tirefit::cli {

// Each subcommand runs with its flags' values; returns the exit code.
int RunCompare(const Run& run);
int RunGrid(const Run& run);
int RunFit(const Run& run);
int RunSynth(const Run& run);
int RunEval(const Run& run);
int RunInfo(const Run& run);
int RunBatch(const Run& run);

/// The subcommand `name`; null if there is none.
const Command* FindCommand(const std::string& name);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_COMMANDS_H_
