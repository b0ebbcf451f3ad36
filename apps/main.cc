// tirefit: identify tire-model parameters from data.
//
//   tirefit compare   grid search, then Ceres from the grid's best cell
//   tirefit grid      the archaeological grid search alone
//   tirefit fit       the Ceres fit alone
//   tirefit batch     many fits from a manifest, on every core
//   tirefit synth     write a synthetic dataset
//   tirefit eval      evaluate a model on the rows of a CSV
//   tirefit info      describe a Magic Formula property file

#include <cstdio>
#include <cstring>
#include <string>

#include <glog/logging.h>

#include "command_line.h"
#include "commands.h"
#include "run.h"
#include "tirefit/version.h"

namespace tirefit::cli {
namespace {

#define TIREFIT_DATA_FLAGS "data", "model", "tir", "columns", TIREFIT_DATA_FILE_FLAGS
#define TIREFIT_DATA_FILE_FLAGS "data_format", "delimiter", "units", "axes"
#define TIREFIT_OUTPUT_FLAGS "json", "format"
#define TIREFIT_CONDITIONING_FLAGS "where", "bin_tolerance", "points_per_bin"
#define TIREFIT_FIGURE_FLAGS "residuals", "plot", "contour"
#define TIREFIT_FIT_FLAGS "free", "fix", "channels", "bounds", "linear_solver", "curvature", \
                          "max_iterations", "loss", "loss_scale", "loss_layout", TIREFIT_WEIGHT_FLAGS
#define TIREFIT_WEIGHT_FLAGS "weights", "bin_weights", "channel_weights"

const Command kCommands[] = {
    {"compare",
     "Runs the archaeological grid search, then a Ceres fit started from the grid's best cell, "
     "on the same data, and prints them side by side. With no flags: Beckman's grid and model "
     "on the bundled Beckman data.",
     "tirefit compare [--data=CSV] [--model=NAME | --tir=FILE] [--grid=NAME=lo:hi:step,...]\n"
     "       [--free=GROUP,... | --fix=GROUP,...] [flags]",
     {TIREFIT_DATA_FLAGS, "grid",
      {"start", "NAME=value,... values of the parameters not searched, which the fit holds if "
                "--free or --fix holds them (default: the model's start values, or the --tir "
                "file's)"},
      TIREFIT_FIT_FLAGS, "threads", "progress", TIREFIT_OUTPUT_FLAGS, TIREFIT_FIGURE_FLAGS,
      TIREFIT_CONDITIONING_FLAGS},
     &RunCompare},
    {"grid",
     "Evaluates chi-square at every cell of a grid over some of the model's parameters (the "
     "others fixed at --start) and reports the best cell and each improvement in loop order.",
     "tirefit grid [--data=CSV] [--model=NAME | --tir=FILE] [--grid=NAME=lo:hi:step,...] [flags]\n"
     "       (--grid is required for every model but magic-trick)",
     {TIREFIT_DATA_FLAGS, "grid", "start",
      {"channels", "CHANNEL,... the channels whose chi-square is searched (default: those the "
                   "searched parameters act on, e.g. fy for PDY1)"},
      TIREFIT_WEIGHT_FLAGS, "threads", "progress", TIREFIT_OUTPUT_FLAGS, TIREFIT_FIGURE_FLAGS,
      TIREFIT_CONDITIONING_FLAGS},
     &RunGrid},
    {"fit",
     "Fits the model to the data by Ceres least squares (the Magic Trick and the Magic "
     "Formula's forces with analytic SIMD kernels, everything else with auto-diff residuals), "
     "by default from the best of several candidate starts (--seeding), and reports the "
     "parameters with standard errors and correlations, per-channel and per-group statistics "
     "and the coefficients the data cannot identify. With --plan: a staged fit.",
     "tirefit fit [--data=CSV] [--model=NAME | --tir=FILE] [--free=GROUP,... | --fix=GROUP,...]\n"
     "       [--start=NAME=v,...] [--tir-out=FILE] [flags]\n"
     "       tirefit fit [--model=NAME | --tir=FILE] --plan=PLAN.json [--start=NAME=v,...]\n"
     "       [--tir-out=FILE] [flags]",
     {"data", "model", "tir", TIREFIT_DATA_FILE_FLAGS,
      {"columns", "VAR:COLUMN,... which CSV column holds each model variable; a variable not "
                  "named is read from its default column: its name, except x (slip_ratio) and y "
                  "(fx) of magic-trick, magic-trick-unscaled and pac89-fx (not with --plan: each "
                  "stage gives its columns)"},
      {"start", "NAME=value,... the start (with --plan: of the first stage; default: the "
                "model's start values, or the --tir file's)"},
      TIREFIT_FIT_FLAGS, "seeding", "plan", "threads", "tir_out", TIREFIT_OUTPUT_FLAGS,
      TIREFIT_FIGURE_FLAGS, TIREFIT_CONDITIONING_FLAGS},
     &RunFit},
    {"batch",
     "Runs many fits, one per row of a manifest CSV, on every core. One process, each data "
     "file read once, a progress bar on stderr, and a summary of every row on stdout (--summary "
     "writes it to a file). A row that cannot run or whose fit fails is a line of the "
     "summary; the exit code is the worst of the rows'. --shard runs every N-th row, --merge "
     "joins the shards' summaries.",
     "tirefit batch --manifest=FILE.csv [--summary=OUT.csv|OUT.json] [--threads=N] [--resume]\n"
     "       [--shard=K/N]\n"
     "       tirefit batch --manifest=FILE.csv --merge=S0.csv,S1.csv,... --summary=OUT.csv",
     {"manifest", "summary", "resume", "shard", "merge",
      {"threads", "fits run at once, each on one thread (0: one per core)"},
      {"progress", "show a progress bar on stderr (a line per tenth of the rows when stderr is "
                   "not a terminal; --noprogress or --no-progress: none)"}},
     &RunBatch},
    {"synth",
     "Writes a dataset: the model evaluated over the full grid of its inputs (first input "
     "outermost), optionally with seeded Gaussian noise. With no flags but --out: Beckman's "
     "Ferrari grid, byte for byte datasets/beckman-ferrari-fx.csv.",
     "tirefit synth --out=CSV [--model=NAME | --tir=FILE] [--params=NAME=v,...]\n"
     "       [--ranges=VAR=lo:hi:step,...] [--columns=VAR:COLUMN,...] [--noise=SIGMA --seed=N]\n"
     "       tirefit synth --tir=FILE --rig-run=RUN.json --out=RUN.dat",
     {{"model", "built-in model: magic-trick, magic-trick-unscaled, pac89-fx, pac89 or pac94 "
                "(default: pac89-fx)"},
      "tir", "params", "ranges",
      {"columns", "VAR:COLUMN,... the column name to write for a model variable (default: its "
                  "name, except x (slip_ratio) and y (fx) of magic-trick, magic-trick-unscaled "
                  "and pac89-fx)"},
      "noise", "seed", "rig_run", "out"},
     &RunSynth},
    {"eval",
     "Evaluates a model (a Magic Formula property file, or a built-in model) on every row of "
     "a CSV: writes the input columns and the model's channels (fx, fy, mz; NAME_model where "
     "the input already has the column).",
     "tirefit eval (--tir=FILE | --model=NAME) --data=IN.csv --out=OUT.csv\n"
     "       [--columns=VAR:COLUMN,...] [--params=NAME=v,...]",
     {{"tir", "a Magic Formula property file (.tir): the model (MF 5.2 or 6.1, from its FITTYP "
              "or PROPERTY_FILE_FORMAT) and the values of its coefficients (this or --model is "
              "required)"},
      {"model", "built-in model: magic-trick, magic-trick-unscaled, pac89-fx, pac89 or pac94 "
                "(this or --tir is required)"},
      {"data", "data file (a CSV with a header line, a TTC .dat run file, '-' for stdin): the "
               "rows to evaluate (required)"},
      TIREFIT_DATA_FILE_FLAGS, "where",
      {"columns", "VAR:COLUMN,... which CSV column holds each model input; an input not named "
                  "is read from its default column: its name, except x (slip_ratio) of "
                  "magic-trick, magic-trick-unscaled and pac89-fx"},
      "params", "out"},
     &RunEval},
    {"info",
     "Describes a Magic Formula property file: its version and how the file says it, its "
     "constants and ranges, its coefficients by group, and which coefficients it leaves out "
     "(they take their default values).",
     "tirefit info --tir=FILE [--format=console|json]",
     {{"tir", "the Magic Formula property file to describe (required)"},
      {"format", "what to print on stdout: console or json"}},
     &RunInfo},
};

void PrintUsage(std::FILE* stream) {
  std::fprintf(stream, "usage: tirefit COMMAND [--flag=value ...]\n\ncommands:\n");
  for (const Command& command : kCommands) {
    std::fprintf(stream, "  %-8s %.*s\n", command.name,
                 static_cast<int>(std::strcspn(command.summary, ".")), command.summary);
  }
  std::fprintf(stream, "\n'tirefit COMMAND --help' lists a command's flags.\n");
}

int UnknownCommand(const std::string& name) {
  std::fprintf(stderr, "tirefit: unknown command '%s'\n", name.c_str());
  PrintUsage(stderr);
  return 2;
}

int Main(int argc, char** argv) {
  if (argc < 2) {
    PrintUsage(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    if (argc == 2) {
      PrintUsage(stdout);
      return 0;
    }
    const Command* command = FindCommand(argv[2]);  // "tirefit help fit"
    if (command == nullptr) return UnknownCommand(argv[2]);
    std::fputs(CommandHelp(*command).c_str(), stdout);
    return 0;
  }
  if (name == "--version") {
    std::printf("tirefit %s\n", Version());
    return 0;
  }
  const Command* command = FindCommand(name);
  if (command == nullptr) return UnknownCommand(name);
  bool help = false;
  Settings settings{};
  Status status = ParseFlags(*command, argc, argv, 2, &help, &settings);
  if (help) {
    std::fputs(CommandHelp(*command).c_str(), stdout);
    return 0;
  }
  Console console;
  if (!status.ok()) return console.Fail(status);
  return command->run(Run{settings, console});
}

}  // namespace

const Command* FindCommand(const std::string& name) {
  for (const Command& command : kCommands) {
    if (name == command.name) return &command;
  }
  return nullptr;
}

}  // namespace tirefit::cli

int main(int argc, char** argv) {
  FLAGS_logtostderr = true;
  // Ceres reports a non-finite residual evaluation (a trial step the solver
  // then rejects, or a start where the model is not finite) as a glog
  // warning of a screenful; the CLI reports failures in one line of its own.
  // Broken invariants (CHECK, FATAL) still print.
  FLAGS_minloglevel = google::GLOG_FATAL;
  google::InitGoogleLogging(argv[0]);
  return tirefit::cli::Main(argc, argv);
}
