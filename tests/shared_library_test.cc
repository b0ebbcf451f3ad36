// Tests of SharedLibrary (util/shared_library.h), the dlopen loader of
// matio and PLplot.

#include "util/shared_library.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace tirefit {
namespace {

TEST(SharedLibraryTest, FindsTheFunctionsOfALibraryByName) {
  // glibc's libm (soname libm.so.6 on every glibc target) has cos, and
  // calling the pointer found gives libm's value.
  std::string error;
  SharedLibrary libm("libm.so.6", &error);
  double (*cosine)(double) = nullptr;
  ASSERT_TRUE(libm.Find("cos", &cosine)) << error;
  EXPECT_EQ(cosine(0.5), std::cos(0.5));
  EXPECT_EQ(error, "");
  int (*missing)(int) = nullptr;
  EXPECT_FALSE(libm.Find("tirefit_no_such_function", &missing));
  EXPECT_EQ(missing, nullptr);
  EXPECT_EQ(error, "libm.so.6 has no tirefit_no_such_function");
}

TEST(SharedLibraryTest, ALibraryThatCannotBeLoadedSaysWhyAndFindsNothing) {
  std::string error;
  SharedLibrary none("libtirefit-no-such-library.so.0", &error);
  EXPECT_NE(error.find("libtirefit-no-such-library.so.0"), std::string::npos) << error;
  void (*function)() = nullptr;
  EXPECT_FALSE(none.Find("anything", &function));
  EXPECT_EQ(function, nullptr);
}

struct Libm {
  double (*cosine)(double) = nullptr;
  double (*sine)(double) = nullptr;
};

bool FindLibm(SharedLibrary* libm, Libm* m) {
  return libm->Find("cos", &m->cosine) && libm->Find("sin", &m->sine);
}

bool FindTooMuch(SharedLibrary* libm, Libm* m) {
  return libm->Find("cos", &m->cosine) && libm->Find("tirefit_no_such_function", &m->sine);
}

TEST(SharedLibraryTest, LoadedFunctionsAreAllFoundOrNoneIsGiven) {
  std::string error = "unset";
  const LoadedFunctions<Libm> libm("libm.so.6", FindLibm);
  const Libm* m = libm.Get(&error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(error, "");
  EXPECT_EQ(m->cosine(0.25), std::cos(0.25));
  EXPECT_EQ(m->sine(0.25), std::sin(0.25));
  const LoadedFunctions<Libm> partial("libm.so.6", FindTooMuch);
  EXPECT_EQ(partial.Get(&error), nullptr);
  EXPECT_EQ(error, "libm.so.6 has no tirefit_no_such_function");
  const LoadedFunctions<Libm> missing("libtirefit-no-such-library.so.0", FindLibm);
  EXPECT_EQ(missing.Get(&error), nullptr);
  EXPECT_NE(error.find("libtirefit-no-such-library.so.0"), std::string::npos) << error;
}

}  // namespace
}  // namespace tirefit
