#include "conditioning.h"

#include "flags.h"
#include "tirefit/data/row_decimation.h"

namespace tirefit::cli {

Status FilterDataset(const Run& run, Dataset* dataset, std::vector<std::string>* notes) {
  std::vector<RowRange> ranges;
  Status status = ParseRowRanges(run.flags.where, &ranges);
  if (!status.ok() || ranges.empty()) return status;
  RowFilterSummary summary;
  status = FilterRows(ranges, dataset, &summary);
  if (!status.ok()) return status;
  for (std::string& note : RowFilterNotes("--where", ranges, summary)) {
    notes->push_back(std::move(note));
  }
  return Status::Ok();
}

Status MakeBinOptions(const Run& run, BinOptions* options) {
  return ParseBinTolerances(run.flags.bin_tolerance, options);
}

Status DecimateData(const Run& run, Inputs* inputs, std::unique_ptr<Objective>* objective) {
  if (run.flags.points_per_bin == 0) return Status::Ok();
  if (run.flags.points_per_bin < 0) return Status::InvalidInput("--points-per-bin: must be >= 1");
  const Objective& full = **objective;
  const ModelInfo& info = full.info();
  const std::string& slip = info.channels[static_cast<size_t>(full.channels()[0])].slip_input;
  const int slip_input = info.FindInput(slip);
  if (slip_input < 0) {
    return Status::InvalidInput("--points-per-bin: model " + info.name + " has no slip input '" +
                                slip + "' to decimate over");
  }
  const int64_t before = inputs->data.num_rows();
  TireData decimated = DecimateRows(inputs->data, full.groups(), slip_input, run.flags.points_per_bin);
  const ObjectiveOptions options = full.options();
  const int32_t bins = full.groups().count();
  objective->reset();  // it points to the rows about to be replaced
  inputs->data = std::move(decimated);
  inputs->conditioning_notes.push_back(
      "--points-per-bin=" + std::to_string(run.flags.points_per_bin) + ": kept " +
      std::to_string(inputs->data.num_rows()) + " of " + std::to_string(before) + " rows (" +
      std::to_string(bins) + (bins == 1 ? " bin" : " bins") + ", spread over " + slip + ")");
  return Objective::Create(*inputs->model, inputs->data, options, objective);
}

std::vector<std::string> BinNotes(const Objective& objective) {
  const RowGroups& groups = objective.groups();
  const int64_t min_rows = objective.options().bins.min_rows;
  const std::vector<int32_t> small = SmallGroups(groups, min_rows);
  if (groups.count() < 2 || small.empty()) return {};
  std::string list;
  for (int32_t g : small) {
    list += (list.empty() ? "" : ", ") + GroupName(groups, g) + " (" +
            std::to_string(groups.rows[static_cast<size_t>(g)]) + ")";
  }
  return {std::to_string(small.size()) + " of " + std::to_string(groups.count()) +
          " bins have fewer than " + std::to_string(min_rows) +
          " rows, too few to show a curve (their statistics say little): " + list};
}

}  // namespace tirefit::cli
