#ifndef TIREFIT_SRC_UTIL_SHARED_LIBRARY_H_
#define TIREFIT_SRC_UTIL_SHARED_LIBRARY_H_

#include <dlfcn.h>

#include <string>

namespace tirefit {

/// A shared library opened with dlopen by its soname, for the libraries
/// tirefit needs only for some inputs or outputs (matio for .mat files,
/// PLplot for figures): loaded when first needed, not mapped at start-up by
/// every process. Closed again when this goes, unless KeepOpen was called.
class SharedLibrary {
 public:
  /// Opens `soname` (RTLD_NOW | RTLD_LOCAL); when it cannot, *error says
  /// why (dlerror) and every Find fails.
  SharedLibrary(const char* soname, std::string* error)
      : soname_(soname), error_(error), handle_(dlopen(soname, RTLD_NOW | RTLD_LOCAL)) {
    if (handle_ == nullptr) {
      const char* why = dlerror();
      *error_ = why != nullptr ? why : soname_;
    }
  }
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;
  ~SharedLibrary() {
    if (handle_ != nullptr && !kept_) dlclose(handle_);
  }

  /// Sets *function to the library's `name`; false, with the error naming
  /// it, when the library is not open or has no such symbol.
  template <typename Function>
  bool Find(const char* name, Function* function) {
    if (handle_ == nullptr) return false;
    *function = reinterpret_cast<Function>(dlsym(handle_, name));
    if (*function == nullptr) *error_ = soname_ + " has no " + name;
    return *function != nullptr;
  }

  /// Keeps the library loaded for the rest of the process (its functions
  /// are in use).
  void KeepOpen() { kept_ = true; }

 private:
  std::string soname_;
  std::string* error_;
  void* handle_;
  bool kept_ = false;
};

/// A struct of function pointers found in the library `soname` by `find`
/// (Find for each; true when all were found), looked up once when this is
/// made, the library kept loaded when they all were. Made as a function's
/// static, it loads the library the first time it is needed, once a process.
template <typename Functions>
class LoadedFunctions {
 public:
  LoadedFunctions(const char* soname, bool (*find)(SharedLibrary*, Functions*)) {
    SharedLibrary library(soname, &error_);
    if (find(&library, &functions_)) library.KeepOpen();
  }

  /// The functions, or null with `error` saying why they could not be
  /// loaded.
  const Functions* Get(std::string* error) const {
    *error = error_;
    return error_.empty() ? &functions_ : nullptr;
  }

 private:
  Functions functions_;
  std::string error_;  // "" when every function was found
};

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_SHARED_LIBRARY_H_
