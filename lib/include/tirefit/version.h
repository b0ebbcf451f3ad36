#ifndef TIREFIT_VERSION_H_
#define TIREFIT_VERSION_H_

namespace tirefit {

/// The library's version, "MAJOR.MINOR.PATCH".
const char* Version();

}  // namespace tirefit

#endif  // TIREFIT_VERSION_H_
