#ifndef TIREFIT_TIREFIT_H_
#define TIREFIT_TIREFIT_H_

/// Everything in one include: data in -> model -> objective -> search / fit
/// -> report out.
#include "tirefit/csv.h"
#include "tirefit/dataset.h"
#include "tirefit/file_io.h"
#include "tirefit/fit.h"
#include "tirefit/fit_data.h"
#include "tirefit/grid_search.h"
#include "tirefit/magic_trick.h"
#include "tirefit/model.h"
#include "tirefit/model_info.h"
#include "tirefit/pacejka89_fx.h"
#include "tirefit/parameter_spec.h"
#include "tirefit/range.h"
#include "tirefit/reporter.h"
#include "tirefit/residual_stats.h"
#include "tirefit/status.h"
#include "tirefit/synth.h"
#include "tirefit/version.h"

#endif  // TIREFIT_TIREFIT_H_
