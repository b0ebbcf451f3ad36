#include "io/matio_library.h"

#include "util/shared_library.h"

namespace tirefit {
namespace {

bool FindMatio(SharedLibrary* matio, MatioLibrary* m) {
  return matio->Find("Mat_Open", &m->Open) && matio->Find("Mat_Close", &m->Close) &&
         matio->Find("Mat_GetVersion", &m->GetVersion) &&
         matio->Find("Mat_LogInitFunc", &m->LogInitFunc) &&
         matio->Find("Mat_VarFree", &m->VarFree) &&
         matio->Find("Mat_VarGetNumberOfFields", &m->VarGetNumberOfFields) &&
         matio->Find("Mat_VarGetStructFieldnames", &m->VarGetStructFieldnames) &&
         matio->Find("Mat_VarRead", &m->VarRead) &&
         matio->Find("Mat_VarReadNextInfo", &m->VarReadNextInfo);
}

}  // namespace

const MatioLibrary* LoadMatio(std::string* error) {
  static const LoadedFunctions<MatioLibrary> matio(TIREFIT_MATIO_SONAME, FindMatio);
  return matio.Get(error);
}

}  // namespace tirefit
