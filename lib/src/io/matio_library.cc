#include "io/matio_library.h"

#include <dlfcn.h>

#include <mutex>

namespace tirefit {
namespace {

// Looks up every function; false (and `error`) if one is missing.
template <typename Function>
bool Find(void* handle, const char* name, Function* function, std::string* error) {
  *function = reinterpret_cast<Function>(dlsym(handle, name));
  if (*function == nullptr) *error = std::string(TIREFIT_MATIO_SONAME) + " has no " + name;
  return *function != nullptr;
}

struct Loaded {
  MatioLibrary library;
  std::string error;  ///< Why it could not be loaded; "" when it was.
};

Loaded Load() {
  Loaded loaded;
  void* handle = dlopen(TIREFIT_MATIO_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    loaded.error = why != nullptr ? why : TIREFIT_MATIO_SONAME;
    return loaded;
  }
  MatioLibrary& m = loaded.library;
  std::string& e = loaded.error;
  const bool all = Find(handle, "Mat_Open", &m.Open, &e) && Find(handle, "Mat_Close", &m.Close, &e) &&
                   Find(handle, "Mat_GetVersion", &m.GetVersion, &e) &&
                   Find(handle, "Mat_LogInitFunc", &m.LogInitFunc, &e) &&
                   Find(handle, "Mat_VarFree", &m.VarFree, &e) &&
                   Find(handle, "Mat_VarGetNumberOfFields", &m.VarGetNumberOfFields, &e) &&
                   Find(handle, "Mat_VarGetStructFieldnames", &m.VarGetStructFieldnames, &e) &&
                   Find(handle, "Mat_VarRead", &m.VarRead, &e) &&
                   Find(handle, "Mat_VarReadNextInfo", &m.VarReadNextInfo, &e);
  if (!all) dlclose(handle);  // kept open for the process's life otherwise
  return loaded;
}

}  // namespace

const MatioLibrary* LoadMatio(std::string* error) {
  static const Loaded loaded = Load();  // thread-safe, once
  *error = loaded.error;
  return loaded.error.empty() ? &loaded.library : nullptr;
}

}  // namespace tirefit
