#ifndef TIREFIT_APPS_PIPELINE_H_
#define TIREFIT_APPS_PIPELINE_H_

#include <memory>
#include <string>
#include <vector>

#include "tirefit/models/magic_formula_file.h"
#include "run.h"
#include "tirefit/tirefit.h"

namespace tirefit {
class StagedFigures;
}  // namespace tirefit

namespace tirefit::cli {

/// The model, its parameter values and the data a subcommand works on,
/// from --model or --tir, --data and --columns.
struct Inputs {
  const Model* model = nullptr;
  /// The --tir file, whose model `model` points to; null for a built-in model.
  std::unique_ptr<MagicFormulaFile> tir;
  std::vector<double> values;          ///< Every parameter: the model's defaults or the file's.
  std::string model_source;            ///< The --tir path, "" for a built-in model.
  std::string data_path;
  TireData data;
  std::vector<std::string> notes;      ///< For the report: inputs the data lack, ...
  /// What --where and --points-per-bin did to the rows, for the notes.
  std::vector<std::string> conditioning_notes;
};

/// The model named by --model (or, with --tir, the file's Magic Formula),
/// `default_model` when neither is given, with its parameter values.
Status LoadModel(const Run& run, const std::string& default_model, Inputs* inputs);

/// LoadModel, then --data (default: the bundled Beckman file; ReadSharedData) filtered by
/// --where and laid out for the model by --columns; warns on stderr of
/// loads that look like kN.
Status LoadInputs(const Run& run, Inputs* inputs);

/// How --data-format, --delimiter, --units and --axes say to read data.
Status MakeDataFileOptions(const Run& run, DataFileOptions* options);

/// --data, or the bundled Beckman file without it.
std::string DataPath(const Settings& flags);

/// The DatasetCache key of DataPath with the flags that say how to read it.
std::string DataKey(const Settings& flags);

/// The columns of --data that LoadInputs reads with `run`'s flags: the
/// model's (ColumnsForModel), --where's and --weights'. Empty (every
/// column) when the model or --columns cannot be read: the run then says
/// why.
std::vector<std::string> ColumnsToRead(const Run& run);

/// The flags ColumnsToRead depends on, as one string: runs with equal keys
/// read the same columns.
std::string ColumnsKey(const Settings& flags);

/// DataPath read as MakeDataFileOptions says, keeping only `columns`
/// (DataFileOptions::columns): from run.datasets when the run has them (a
/// batch: the file keeps the columns of all the rows that share it), else
/// from the file.
Status ReadSharedData(const Run& run, const std::vector<std::string>& columns,
                      std::shared_ptr<const Dataset>* dataset);

/// Reads the data file `path` ("-": stdin) as those flags say.
Status ReadData(const Run& run, const std::string& path, Dataset* dataset);

/// "tirefit: warning: ...: every load is below 50 N ... (are these kN?)" on
/// stderr when `data`'s loads look like kN.
void WarnOfLoadsInKilonewtons(const Run& run, const ModelInfo& model, const TireData& data);

/// The free set from --free or --fix; with neither, every parameter the
/// model uses.
Status ParseFreeFlags(const Run& run, const ModelInfo& model, std::vector<bool>* free);

/// The objective over `free`, with --channels, --bounds and --bin-tolerance,
/// and the loss and weights (MakeWeightingOptions).
Status MakeObjective(const Run& run, const Inputs& inputs, const std::vector<bool>& free,
                     std::unique_ptr<Objective>* objective);

/// The parameter values with --start applied.
Status MakeStart(const Run& run, const Inputs& inputs, std::vector<double>* start);

/// Grid options from --grid (default: Beckman's grid for magic-trick),
/// --start, --threads and --progress.
Status MakeGridOptions(const Run& run, const Inputs& inputs, GridSearchOptions* options);

/// Fit options from --linear_solver, --curvature, --max_iterations and --threads;
/// a batch row without --json skips the standard errors.
Status MakeFitOptions(const Run& run, FitOptions* options);

/// Checks --format before any work is done.
Status CheckFormat(const Run& run);

/// Notes on how `data` met the model's inputs: inputs the data lack and
/// the value taken instead, and rows clamped to the model's valid range
/// (`clamped`: per input, as PreparedInputs counts them; may be empty).
std::vector<std::string> InputNotes(const ModelInfo& model, const TireData& data,
                                    const std::vector<int64_t>& clamped);

/// The clamped-rows part of InputNotes.
std::vector<std::string> ClampedNotes(const ModelInfo& model, const std::vector<int64_t>& clamped);

/// "tirefit: note: NOTE" on stderr for each, for commands whose stdout is
/// data.
void PrintNotes(const Run& run, const std::vector<std::string>& notes);

/// Sets the report notes of `inputs` from what `objective` made of its data:
/// the conditioning notes, the InputNotes and the BinNotes.
void AddObjectiveNotes(const Objective& objective, Inputs* inputs);

/// Refuses --tir-out without --tir before any work is done.
Status CheckTirOut(const Run& run);

/// Adds --tir-out to `files`: the --tir file with `values`. Nothing when
/// --tir-out is empty.
Status AddTirOut(const Run& run, const Inputs& inputs, const std::vector<double>& values,
                 std::vector<FileContents>* files);

/// "tirefit: --tir-out: FILE not written: WHY" on stderr, when --tir-out
/// was given.
void SayTirOutNotWritten(const Run& run, const std::string& why);

/// Writes `files` all or nothing (WriteFilesAtomically; unsynced, and noted
/// in run.written, for a batch row), then commits `figures` (renames them
/// to their names; may be null), then writes `text` to stdout. Returns 0, or the exit code of the failure to write (nothing
/// is printed then; uncommitted figures are removed with `figures`).
int Emit(const Run& run, const std::vector<FileContents>& files, const std::string& text,
         StagedFigures* figures = nullptr);

/// Emits `files`, --json and `figures`, and the report in --format on
/// stdout. Returns the exit code: 2 when a file cannot be written, 1 when a
/// fit in the report did not converge, else 0.
int Publish(const Run& run, const RunReport& report, std::vector<FileContents> files = {},
            StagedFigures* figures = nullptr);

/// The RunReport of `inputs` with the given halves.
RunReport MakeReport(const Inputs& inputs, const GridSearchSummary* grid, const FitSummary* fit,
                     const SeedingSummary* seeding = nullptr);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_PIPELINE_H_
