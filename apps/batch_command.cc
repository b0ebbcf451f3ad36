// tirefit batch: a manifest's fits on a pool of threads, a summary of each.

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <thread>
#include <unordered_map>
#include <vector>

#include <gflags/gflags.h>

#include "batch_progress.h"
#include "batch_summary.h"
#include "commands.h"
#include "dataset_cache.h"
#include "pipeline.h"
#include "text_table.h"
#include "written_files.h"

namespace tirefit::cli {
namespace {

// fit's flags a manifest may not set, and why.
constexpr std::pair<const char*, const char*> kNotPerRow[] = {
    {"format", "the batch prints its summary, not each fit's report"},
    {"threads", "give the batch --threads: each fit runs on one thread"},
    {"progress", "give the batch --progress"},
    {"plan", "a staged fit runs with tirefit fit --plan"},
};

// The columns whose cells name files (plot: a directory of figures) a row
// writes.
constexpr const char* kOutputColumns[] = {"json", "tir-out", "residuals", "plot"};

struct ParsedCells;

// One manifest row, ready to run or already settled (an input error, or
// resumed from its outputs). Its flags are made from its parsed cells when
// needed (RowParser::Flags), not kept: a Settings a row was 1.3 kB of
// fresh memory, and its page faults were most of what preparing a batch of
// 1000 rows cost.
struct Job {
  const TextTable::Row* row = nullptr;
  const ParsedCells* cells = nullptr;
  std::string data_key;     // DataKey of its flags
  std::string columns_key;  // ColumnsKey of its flags
  bool run = false;
  BatchRow result;
};

// The index of `column` (spelt with dashes or underscores in the header),
// -1 when the manifest has no such column.
int ColumnOf(const TextTable& manifest, const std::string& column) {
  const std::string flag = FlagName(column);
  for (size_t j = 0; j < manifest.columns.size(); ++j) {
    if (FlagName(manifest.columns[j]) == flag) return static_cast<int>(j);
  }
  return -1;
}

// The cell of the column at `index` (ColumnOf), "" for no column.
std::string CellAt(const TextTable::Row& row, int index) {
  return index < 0 ? std::string() : row.cells[static_cast<size_t>(index)];
}

std::string Cell(const TextTable& manifest, const TextTable::Row& row, const std::string& column) {
  return CellAt(row, ColumnOf(manifest, column));
}

Status ParseShard(const std::string& text, int* k, int* n) {
  *k = 0;
  *n = 1;
  if (text.empty()) return Status::Ok();
  const size_t slash = text.find('/');
  char* end = nullptr;
  const long first = std::strtol(text.c_str(), &end, 10);
  const bool k_ok = slash != std::string::npos && end == text.c_str() + slash && slash > 0;
  const long second = k_ok ? std::strtol(text.c_str() + slash + 1, &end, 10) : 0;
  if (!k_ok || *end != '\0' || slash + 1 == text.size() || second < 1 || second > 1000000 ||
      first < 0 || first >= second) {
    return Status::InvalidInput("--shard: '" + text + "' is not K/N with 0 <= K < N");
  }
  *k = static_cast<int>(first);
  *n = static_cast<int>(second);
  return Status::Ok();
}

Status CheckSummaryPath(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (path.empty() || extension == ".csv" || extension == ".json") return Status::Ok();
  return Status::InvalidInput("--summary: " + path + ": name a .csv or a .json file");
}

// The header: id and data, then fit's flags a row may set.
Status CheckColumns(const TextTable& manifest, const Command& fit) {
  const std::string where = manifest.source + ":1: ";
  for (const char* required : {"id", "data"}) {
    if (manifest.Find(required) < 0) {
      return Status::InvalidInput(where + "no '" + required + "' column (a manifest has id, data "
                                  "and any of fit's flags without dashes)");
    }
  }
  std::map<std::string, std::string> flags;  // each flag in one column
  for (const std::string& column : manifest.columns) {
    if (column == "id") continue;
    const auto [it, fresh] = flags.emplace(FlagName(column), column);
    if (!fresh) {
      return Status::InvalidInput(where + "columns '" + it->second + "' and '" + column +
                                  "' set the same flag");
    }
    Status status = CheckFlagName(fit, column);
    if (!status.ok()) return Status::InvalidInput(where + "column '" + column + "': " + status.message());
    for (const auto& [flag, why] : kNotPerRow) {
      if (FlagName(column) == flag) {
        return Status::InvalidInput(where + "column '" + column + "': not a row's flag (" + why + ")");
      }
    }
  }
  return Status::Ok();
}

// Every id present and unique; no file written by two rows, or written by
// one and read by another, or the summary.
Status CheckRows(const TextTable& manifest, const std::string& summary) {
  std::unordered_map<std::string, int64_t> ids;
  std::map<std::string, std::string> outputs;  // normal path -> "LINE: column"
  if (!summary.empty()) outputs[std::filesystem::path(summary).lexically_normal()] = "--summary";
  const int id_column = ColumnOf(manifest, "id");
  std::vector<int> output_columns;
  for (const char* column : kOutputColumns) output_columns.push_back(ColumnOf(manifest, column));
  for (const TextTable::Row& row : manifest.rows) {
    const auto line = [&] { return manifest.source + ":" + std::to_string(row.line); };
    const std::string id = CellAt(row, id_column);
    if (id.empty()) return Status::InvalidInput(line() + ": the row has no id");
    const auto [it, fresh] = ids.emplace(id, row.line);
    if (!fresh) {
      return Status::InvalidInput(line() + ": id '" + id + "' is also the id of line " +
                                  std::to_string(it->second));
    }
    for (size_t c = 0; c < output_columns.size(); ++c) {
      const char* column = kOutputColumns[c];
      const std::string cell = CellAt(row, output_columns[c]);
      if (cell.empty()) continue;
      const std::string path = std::filesystem::path(cell).lexically_normal();
      const auto [other, added] = outputs.emplace(path, line() + ": " + column);
      if (!added) {
        return Status::InvalidInput(line() + ": " + column + " '" + cell + "' is also written by " +
                                    other->second + " (one would overwrite the other)");
      }
    }
  }
  const int data_column = ColumnOf(manifest, "data");
  for (const TextTable::Row& row : manifest.rows) {
    const std::string data = CellAt(row, data_column);
    const auto it = outputs.find(std::filesystem::path(data).lexically_normal());
    if (!data.empty() && it != outputs.end()) {
      return Status::InvalidInput(manifest.source + ":" + std::to_string(row.line) + ": data '" +
                                  data + "' is written by " + it->second);
    }
  }
  return Status::Ok();
}

// Puts the flags it names back as they were when it was made, so that a
// row's flags do not outlive the row. (gflags' FlagSaver copies every flag
// of the program twice a row: 9 % of a batch of small fits.)
class FlagRestorer {
 public:
  explicit FlagRestorer(const std::vector<std::string>& names) {
    for (const std::string& name : names) {
      std::string value;
      if (gflags::GetCommandLineOption(name.c_str(), &value)) saved_.emplace_back(name, value);
    }
  }
  FlagRestorer(const FlagRestorer&) = delete;
  FlagRestorer& operator=(const FlagRestorer&) = delete;
  ~FlagRestorer() {
    for (const auto& [name, value] : saved_) gflags::SetCommandLineOption(name.c_str(), value.c_str());
  }

 private:
  std::vector<std::pair<std::string, std::string>> saved_;
};

// The files a row names on its own (most rows of a programme differ only in
// these): a row's other cells are parsed once for every row that has the
// same, and these set on a copy.
constexpr FileSetting kRowFiles[] = {{"data", &Settings::data},
                                     {"json", &Settings::json},
                                     {"tir_out", &Settings::tir_out},
                                     {"residuals", &Settings::residuals},
                                     {"plot", &Settings::plot}};

// A row's flags parsed from its cells other than its files, and whether
// they parsed.
struct ParsedCells {
  Status status;
  Settings flags;
};

// Parses a row's flags from its cells, once for each combination of the
// cells that are not its files (kRowFiles), with fit's checks and messages.
class RowParser {
 public:
  RowParser(const TextTable& manifest, const Command& fit) : manifest_(manifest), fit_(fit) {
    file_columns_.assign(manifest.columns.size(), nullptr);
    for (const FileSetting& file : kRowFiles) {
      const int j = ColumnOf(manifest, file.flag);
      if (j >= 0) file_columns_[static_cast<size_t>(j)] = &file;
    }
  }

  /// The parse of the row's cells that are not its files, as fit parses
  /// them from a command line (the same checks, the same messages) over
  /// fit's defaults: once for each distinct set of them. Not thread-safe
  /// (gflags' flags are the process's).
  const ParsedCells& Cells(const TextTable::Row& row) {
    std::string key;  // the cells parsed, each after its column's index
    for (size_t j = 0; j < manifest_.columns.size(); ++j) {
      if (Parsed(row, j)) key += std::to_string(j) + '=' + row.cells[j] + '\0';
    }
    auto it = parsed_.find(key);
    if (it == parsed_.end()) it = parsed_.emplace(key, ParseCells(row)).first;
    return it->second;
  }

  /// The row's flags: those of `cells` (Cells of the row) with the row's
  /// own files; each fit on one thread. Safe to call from several threads.
  Settings Flags(const ParsedCells& cells, const TextTable::Row& row) const {
    Settings flags = cells.flags;
    for (size_t j = 0; j < manifest_.columns.size(); ++j) {
      if (file_columns_[j] != nullptr && !row.cells[j].empty()) {
        flags.*(file_columns_[j]->value) = row.cells[j];
      }
    }
    return flags;
  }

  /// Whether the row's cells parsed and its flags (Flags of the row) pass
  /// fit's checks.
  Status Check(const ParsedCells& cells, const Settings& flags) const {
    if (!cells.status.ok()) return cells.status;
    if (flags.data.empty()) return Status::InvalidInput("data: empty (required)");
    if (flags.data == "-") {
      return Status::InvalidInput("data: '-' (standard input) is not a batch row's file");
    }
    return CheckOutputsAreNotInputs(fit_, flags);
  }

 private:
  // Whether the row's cell j is one ParseCells parses: not the id, not a
  // file of the row's own, not empty (fit's default).
  bool Parsed(const TextTable::Row& row, size_t j) const {
    return manifest_.columns[j] != "id" && file_columns_[j] == nullptr && !row.cells[j].empty();
  }

  // ParseFlags of the row's cells that are not its files (empty cells are
  // fit's defaults), then Settings; the flags are put back after.
  ParsedCells ParseCells(const TextTable::Row& row) const {
    std::vector<std::string> arguments;
    std::vector<std::string> names;
    for (size_t j = 0; j < manifest_.columns.size(); ++j) {
      if (!Parsed(row, j)) continue;
      arguments.push_back("--" + manifest_.columns[j] + "=" + row.cells[j]);
      names.push_back(FlagName(manifest_.columns[j]));
    }
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    const FlagRestorer defaults(names);  // the next parse starts from the defaults again
    ParsedCells parsed{};  // flags zeroed: a failed parse leaves them unset
    bool help = false;
    parsed.status =
        ParseFlags(fit_, static_cast<int>(argv.size()), argv.data(), 0, &help, &parsed.flags);
    parsed.flags.threads = 1;
    parsed.flags.progress = false;
    return parsed;
  }

  const TextTable& manifest_;
  const Command& fit_;
  std::vector<const FileSetting*> file_columns_;  // per column: the file it names, or null
  std::map<std::string, ParsedCells> parsed_;
};

// Whether `path` is a file with something in it (a file renamed into place
// unsynced can be empty after the machine crashed before the batch's sync).
bool HasContents(const std::string& path) {
  struct stat info;
  return stat(path.c_str(), &info) == 0 && info.st_size > 0;
}

// --resume: a row whose json reports a converged fit and whose other
// outputs exist, not empty, is settled from its json.
bool Resume(const Settings& flags, Job* job) {
  if (flags.json.empty() || !HasContents(flags.json)) return false;
  for (const std::string* output : {&flags.tir_out, &flags.residuals}) {
    if (!output->empty() && !HasContents(*output)) return false;
  }
  std::string text;
  if (!ReadFileToString(flags.json, &text).ok()) return false;
  BatchRow row;
  row.id = job->result.id;
  bool converged = false;
  if (!ReadFitReport(text, flags.json, &row, &converged).ok() || !converged) return false;
  row.status = StatusOfExitCode(0);
  job->result = std::move(row);
  return true;
}

// Runs work(i) for i = 0..n−1 on up to `threads` threads (this one among
// them), each taking the next i as it is free.
void RunOnThreads(int threads, size_t n, const std::function<void(size_t)>& work) {
  std::atomic<size_t> next{0};
  auto take = [&] {
    for (size_t i = next++; i < n; i = next++) work(i);
  };
  const int workers = std::max(1, static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), n)));
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(take);
  take();
  for (std::thread& thread : pool) thread.join();
}

// The jobs of the rows this shard runs, in manifest order: their cells
// parsed, their flags completed and checked. (On one thread: handing half
// of 1000 rows to a second thread took longer than the rows took.)
std::vector<Job> MakeJobs(const TextTable& manifest, RowParser* parser, int shard, int shards,
                          bool resume, int* resumed) {
  std::vector<Job> jobs;
  jobs.reserve(manifest.rows.size() / static_cast<size_t>(shards) + 1);
  *resumed = 0;
  const int id_column = ColumnOf(manifest, "id");
  Settings flags;
  for (size_t i = static_cast<size_t>(shard); i < manifest.rows.size();
       i += static_cast<size_t>(shards)) {
    Job job;
    job.row = &manifest.rows[i];
    job.result.id = CellAt(*job.row, id_column);
    job.cells = &parser->Cells(*job.row);
    flags = parser->Flags(*job.cells, *job.row);
    const Status status = parser->Check(*job.cells, flags);
    if (!status.ok()) {
      job.result.exit_code = ExitCode(status);
      job.result.status = StatusOfExitCode(job.result.exit_code);
      job.result.message = manifest.source + ":" + std::to_string(job.row->line) + ": " +
                           status.message();
    } else if (resume && Resume(flags, &job)) {
      ++*resumed;
    } else {
      job.run = true;
      job.data_key = DataKey(flags);
      job.columns_key = ColumnsKey(flags);
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

// Runs `job`'s fit, its messages and report kept for its summary line, its
// files noted in `written`.
void RunJob(const Command& fit, const RowParser& parser, DatasetCache* datasets,
            WrittenFiles* written, Job* job) {
  Console console = Console::Capturing();
  BatchRow& result = job->result;
  const Settings flags = parser.Flags(*job->cells, *job->row);
  const Run run{flags, console, datasets, &result, written};
  const auto start = std::chrono::steady_clock::now();
  const int code = fit.run(run);
  datasets->Release(job->data_key);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exit_code = code;
  result.status = StatusOfExitCode(code);
  // Why it failed, before the warnings RecordFit gave.
  std::string failure;
  for (const std::string& message : console.messages()) {
    if (code == 0 || message.rfind("note: ", 0) == 0) continue;
    failure += (failure.empty() ? "" : "; ") + message;
  }
  if (!failure.empty()) result.message = failure + (result.message.empty() ? "" : "; " + result.message);
}

// Runs the jobs that run on `threads` threads, each taking the next job in
// manifest order, then makes the files they wrote durable, with one flush
// of each file system they are on.
Status RunJobs(const Command& fit, const RowParser& parser, int threads, bool show_progress,
               std::vector<Job>* jobs) {
  DatasetCache datasets;
  WrittenFiles written;
  std::vector<Job*> pending;
  // Rows of one ColumnsKey (a programme of one .tir) load the model once here.
  std::map<std::string, std::vector<std::string>> columns_of;
  for (Job& job : *jobs) {
    if (!job.run) continue;
    auto it = columns_of.find(job.columns_key);
    if (it == columns_of.end()) {
      const Settings flags = parser.Flags(*job.cells, *job.row);
      Console quiet = Console::Capturing();
      it = columns_of.emplace(job.columns_key, ColumnsToRead(Run{flags, quiet})).first;
    }
    datasets.AddUse(job.data_key, it->second);
    pending.push_back(&job);
  }
  BatchProgress progress(static_cast<int64_t>(pending.size()), show_progress);
  RunOnThreads(threads, pending.size(), [&](size_t i) {
    RunJob(fit, parser, &datasets, &written, pending[i]);
    progress.RowDone(pending[i]->result.exit_code != 0);
  });
  progress.Finish();
  return SyncFileSystems(written.paths());
}

// Writes --summary (all or nothing) and prints the table; the worst exit
// code of the rows, or 2 if the summary cannot be written.
int Report(const Run& run, const std::vector<BatchRow>& rows) {
  std::vector<FileContents> files;
  if (!run.flags.summary.empty()) {
    const bool json = std::filesystem::path(run.flags.summary).extension() == ".json";
    files.push_back({run.flags.summary, json ? FormatSummaryJson(rows) : FormatSummaryCsv(rows)});
  }
  const int code = Emit(run, files, FormatSummaryTable(rows));
  return code != 0 ? code : WorstExitCode(rows);
}

Status ReadManifest(const Run& run, TextTable* manifest) {
  if (run.flags.manifest.empty()) {
    return Status::InvalidInput("--manifest: required (a CSV, one fit per row)");
  }
  if (run.flags.manifest == "-") {
    return Status::InvalidInput("--manifest: a file, not standard input");
  }
  return ReadTextTable(run.flags.manifest, manifest);
}

// --merge: the shards' summaries in the manifest's order, each row once.
int RunMerge(const Run& run) {
  TextTable manifest;
  Status status = ReadManifest(run, &manifest);
  if (status.ok() && run.flags.summary.empty()) {
    status = Status::InvalidInput("--summary: required with --merge (the merged summary)");
  }
  if (status.ok() && (run.flags.resume || !run.flags.shard.empty())) {
    status = Status::InvalidInput("--merge: not used with --resume or --shard");
  }
  if (status.ok()) status = CheckSummaryPath(run.flags.summary);
  if (status.ok()) status = CheckRows(manifest, "");
  if (!status.ok()) return run.console.Fail(status);
  std::map<std::string, BatchRow> merged;
  std::map<std::string, std::string> from;
  for (const std::string& path : SplitCommaList(run.flags.merge)) {
    std::string text;
    std::vector<BatchRow> rows;
    status = ReadFileToString(path, &text);
    if (status.ok()) status = ParseSummary(text, path, &rows);
    if (!status.ok()) return run.console.Fail(Status(status.code(), "--merge: " + status.message()));
    for (BatchRow& row : rows) {
      const auto [it, fresh] = from.emplace(row.id, path);
      if (!fresh) {
        return run.console.Fail(Status::InvalidInput("--merge: " + path + ": row '" + row.id +
                                                     "' is also in " + it->second));
      }
      merged[row.id] = std::move(row);
    }
  }
  std::vector<BatchRow> rows;
  for (const TextTable::Row& row : manifest.rows) {
    const std::string id = Cell(manifest, row, "id");
    const auto it = merged.find(id);
    if (it == merged.end()) {
      return run.console.Fail(Status::InvalidInput(
          "--merge: row '" + id + "' (" + manifest.source + ":" + std::to_string(row.line) +
          ") is in none of the summaries (a shard missing?)"));
    }
    rows.push_back(std::move(it->second));
    merged.erase(it);
  }
  if (!merged.empty()) {
    return run.console.Fail(Status::InvalidInput("--merge: row '" + merged.begin()->first +
                                                 "' of " + from[merged.begin()->first] +
                                                 " is not in " + manifest.source));
  }
  return Report(run, rows);
}

}  // namespace

int RunBatch(const Run& run) {
  if (!run.flags.merge.empty()) return RunMerge(run);
  const Command& fit = *FindCommand("fit");
  TextTable manifest;
  int shard = 0, shards = 1;
  Status status = ReadManifest(run, &manifest);
  if (status.ok()) status = ParseShard(run.flags.shard, &shard, &shards);
  if (status.ok()) status = CheckSummaryPath(run.flags.summary);
  if (status.ok() && run.flags.threads < 0) status = Status::InvalidInput("--threads: must be >= 0");
  if (status.ok()) status = CheckColumns(manifest, fit);
  if (status.ok()) status = CheckRows(manifest, run.flags.summary);
  if (!status.ok()) return run.console.Fail(status);
  const int threads = run.flags.threads > 0
                          ? run.flags.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  int resumed = 0;
  RowParser parser(manifest, fit);
  std::vector<Job> jobs = MakeJobs(manifest, &parser, shard, shards, run.flags.resume, &resumed);
  if (resumed > 0) {
    run.console.Say("batch: " + std::to_string(resumed) + " of " + std::to_string(jobs.size()) +
                    " rows resumed from their outputs");
  }
  status = RunJobs(fit, parser, threads, run.flags.progress, &jobs);
  if (!status.ok()) return run.console.Fail(status);
  std::vector<BatchRow> rows;
  rows.reserve(jobs.size());
  for (Job& job : jobs) rows.push_back(std::move(job.result));
  return Report(run, rows);
}

}  // namespace tirefit::cli
