#include "io/matio_library.h"

#include "util/shared_library.h"

namespace tirefit {
namespace {

struct Loaded {
  MatioLibrary library;
  std::string error;  ///< Why it could not be loaded; "" when it was.
};

Loaded Load() {
  Loaded loaded;
  SharedLibrary matio(TIREFIT_MATIO_SONAME, &loaded.error);
  MatioLibrary& m = loaded.library;
  const bool all = matio.Find("Mat_Open", &m.Open) && matio.Find("Mat_Close", &m.Close) &&
                   matio.Find("Mat_GetVersion", &m.GetVersion) &&
                   matio.Find("Mat_LogInitFunc", &m.LogInitFunc) &&
                   matio.Find("Mat_VarFree", &m.VarFree) &&
                   matio.Find("Mat_VarGetNumberOfFields", &m.VarGetNumberOfFields) &&
                   matio.Find("Mat_VarGetStructFieldnames", &m.VarGetStructFieldnames) &&
                   matio.Find("Mat_VarRead", &m.VarRead) &&
                   matio.Find("Mat_VarReadNextInfo", &m.VarReadNextInfo);
  if (all) matio.KeepOpen();
  return loaded;
}

}  // namespace

const MatioLibrary* LoadMatio(std::string* error) {
  static const Loaded loaded = Load();  // thread-safe, once
  *error = loaded.error;
  return loaded.error.empty() ? &loaded.library : nullptr;
}

}  // namespace tirefit
