#include "tirefit/version.h"

namespace tirefit {

const char* Version() { return TIREFIT_VERSION; }

}  // namespace tirefit
