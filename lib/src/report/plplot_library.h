#ifndef TIREFIT_SRC_REPORT_PLPLOT_LIBRARY_H_
#define TIREFIT_SRC_REPORT_PLPLOT_LIBRARY_H_

#include <plplot/plplot.h>

#include <string>

namespace tirefit {

/// The PLplot C functions the figures call (named as plstream names them),
/// loaded from PLplot's shared library (TIREFIT_PLPLOT_SONAME, e.g.
/// libplplot.so.17) the first time a figure is drawn instead of linked:
/// PLplot and its C++ layer bring 14 shared libraries (fonts, images, its
/// drivers' loader) that every tirefit process would otherwise map at
/// start-up, plotting or not (2 ms of a 10 ms `tirefit fit` on the AMD VM).
struct PlplotLibrary {
  decltype(&c_pladv) adv = nullptr;
  decltype(&c_plbox) box = nullptr;
  decltype(&c_plcol0) col0 = nullptr;
  decltype(&c_plcolorbar) colorbar = nullptr;
  decltype(&c_plend1) end1 = nullptr;
  decltype(&c_plfill) fill = nullptr;
  decltype(&c_plinit) init = nullptr;
  decltype(&c_pljoin) join = nullptr;
  decltype(&c_pllab) lab = nullptr;
  decltype(&c_pllegend) legend = nullptr;
  decltype(&c_plline) line = nullptr;
  decltype(&c_plmkstrm) mkstrm = nullptr;
  decltype(&plsabort) sabort = nullptr;
  decltype(&c_plschr) schr = nullptr;
  decltype(&c_plscmap0) scmap0 = nullptr;
  decltype(&c_plscmap1l) scmap1l = nullptr;
  decltype(&c_plsdev) sdev = nullptr;
  decltype(&c_plsfnam) sfnam = nullptr;
  decltype(&c_plshades) shades = nullptr;
  decltype(&c_plspage) spage = nullptr;
  decltype(&c_plstring) string = nullptr;
  decltype(&c_plsxax) sxax = nullptr;
  decltype(&c_plsyax) syax = nullptr;
  decltype(&c_plvpor) vpor = nullptr;
  decltype(&c_plwidth) width = nullptr;
  decltype(&c_plwind) wind = nullptr;
};

/// PLplot, loaded on the first call (once a process; later calls return
/// the same). Null when it cannot be loaded, with `error` saying why.
const PlplotLibrary* LoadPlplot(std::string* error);

}  // namespace tirefit

#endif  // TIREFIT_SRC_REPORT_PLPLOT_LIBRARY_H_
