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

}  // namespace
}  // namespace tirefit
