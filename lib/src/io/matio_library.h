#ifndef TIREFIT_SRC_IO_MATIO_LIBRARY_H_
#define TIREFIT_SRC_IO_MATIO_LIBRARY_H_

#include <matio.h>

#include <string>

namespace tirefit {

/// The matio functions ReadMat calls, loaded from matio's shared library
/// (TIREFIT_MATIO_SONAME, e.g. libmatio.so.11) the first time a .mat file is
/// read instead of linked: matio brings HDF5 and through it curl, TLS and
/// Kerberos, 31 shared libraries that every process using tirefit would
/// otherwise load at start-up (25 ms of each `tirefit` run on the AMD VM,
/// whether it reads a .mat file or not).
struct MatioLibrary {
  decltype(&Mat_Open) Open = nullptr;
  decltype(&Mat_Close) Close = nullptr;
  decltype(&Mat_GetVersion) GetVersion = nullptr;
  decltype(&Mat_LogInitFunc) LogInitFunc = nullptr;
  decltype(&Mat_VarFree) VarFree = nullptr;
  decltype(&Mat_VarGetNumberOfFields) VarGetNumberOfFields = nullptr;
  decltype(&Mat_VarGetStructFieldnames) VarGetStructFieldnames = nullptr;
  decltype(&Mat_VarRead) VarRead = nullptr;
  decltype(&Mat_VarReadNextInfo) VarReadNextInfo = nullptr;
};

/// matio, loaded on the first call (once a process; later calls return the
/// same). Null when it cannot be loaded, with `error` saying why (dlerror).
const MatioLibrary* LoadMatio(std::string* error);

}  // namespace tirefit

#endif  // TIREFIT_SRC_IO_MATIO_LIBRARY_H_
