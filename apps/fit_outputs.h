#ifndef TIREFIT_APPS_FIT_OUTPUTS_H_
#define TIREFIT_APPS_FIT_OUTPUTS_H_

#include <vector>

#include "pipeline.h"
#include "tirefit/report/plots.h"

namespace tirefit::cli {

/// Checks --plot (an existing directory), --contour (needs --plot) and
/// --residuals before any work is done.
Status CheckFitOutputs(const Run& run);

/// What --residuals and --plot make of a run, the fit's parameters if it has
/// a fit, else the grid's best cell's: the residual table added to `files`,
/// and the figures rendered into temporary files of the --plot directory
/// (`figures`, which Publish commits). The χ² map (--contour; by default A
/// and P for the Magic Trick) marks the grid's best cell and the Ceres
/// optimum, the other parameters at the fit's values; a parameter the grid
/// searched spans the grid's axis (`grid_options`; null without a grid).
Status AddFitOutputs(const Run& run, const Objective& objective, const GridSearchOptions* grid_options,
                     const GridSearchSummary* grid, const FitSummary* fit, std::vector<FileContents>* files,
                     StagedFigures* figures);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_FIT_OUTPUTS_H_
