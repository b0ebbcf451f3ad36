#ifndef TIREFIT_APPS_WEIGHTING_H_
#define TIREFIT_APPS_WEIGHTING_H_

#include "run.h"
#include "tirefit/tirefit.h"

namespace tirefit::cli {

/// The loss and weights of an objective from --loss, --loss-scale,
/// --loss-layout, --bin-weights and --channel-weights (the row weights of
/// --weights come with the data: ReadWeightColumn). The grid takes no loss
/// flag (it searches the least-squares χ²), so its loss stays none.
Status MakeWeightingOptions(const Run& run, ObjectiveOptions* options);

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_WEIGHTING_H_
