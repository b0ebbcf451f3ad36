#ifndef TIREFIT_APPS_CONDITIONING_H_
#define TIREFIT_APPS_CONDITIONING_H_

#include <memory>
#include <string>
#include <vector>

#include "pipeline.h"

namespace tirefit::cli {

/// --where on `dataset`, in the file's units and axes (before MakeTireData
/// converts them): keeps the rows inside every range and adds to `notes`
/// one line per range with the rows it removed. Nothing without the flag.
Status FilterDataset(const Run& run, Dataset* dataset, std::vector<std::string>* notes);

/// The binning --bin-tolerance asks for (SI tolerances over BinOptions'
/// defaults).
Status MakeBinOptions(const Run& run, BinOptions* options);

/// --points-per-bin: keeps at most N rows of each bin of `*objective`,
/// stratified over the slip input of its first fitted channel
/// (DecimateRows), and makes the objective again, with the same options,
/// over the rows kept; a note in `inputs` gives the rows before and after.
/// Nothing without the flag.
Status DecimateData(const Run& run, Inputs* inputs, std::unique_ptr<Objective>* objective);

/// A note listing the bins of `objective` with fewer rows than
/// BinOptions::min_rows, when the data have more than one bin; none else.
std::vector<std::string> BinNotes(const Objective& objective);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_CONDITIONING_H_
