#include "report/plplot_library.h"

#include "util/shared_library.h"

namespace tirefit {
namespace {

bool FindPlplot(SharedLibrary* plplot, PlplotLibrary* p) {
  return plplot->Find("c_pladv", &p->adv) && plplot->Find("c_plbox", &p->box) &&
         plplot->Find("c_plcol0", &p->col0) && plplot->Find("c_plcolorbar", &p->colorbar) &&
         plplot->Find("c_plend1", &p->end1) && plplot->Find("c_plfill", &p->fill) &&
         plplot->Find("c_plinit", &p->init) && plplot->Find("c_pljoin", &p->join) &&
         plplot->Find("c_pllab", &p->lab) && plplot->Find("c_pllegend", &p->legend) &&
         plplot->Find("c_plline", &p->line) && plplot->Find("c_plmkstrm", &p->mkstrm) &&
         plplot->Find("plsabort", &p->sabort) && plplot->Find("c_plschr", &p->schr) &&
         plplot->Find("c_plscmap0", &p->scmap0) && plplot->Find("c_plscmap1l", &p->scmap1l) &&
         plplot->Find("c_plsdev", &p->sdev) && plplot->Find("c_plsfnam", &p->sfnam) &&
         plplot->Find("c_plshades", &p->shades) && plplot->Find("c_plspage", &p->spage) &&
         plplot->Find("c_plstring", &p->string) && plplot->Find("c_plsxax", &p->sxax) &&
         plplot->Find("c_plsyax", &p->syax) && plplot->Find("c_plvpor", &p->vpor) &&
         plplot->Find("c_plwidth", &p->width) && plplot->Find("c_plwind", &p->wind);
}

}  // namespace

const PlplotLibrary* LoadPlplot(std::string* error) {
  static const LoadedFunctions<PlplotLibrary> plplot(TIREFIT_PLPLOT_SONAME, FindPlplot);
  return plplot.Get(error);
}

}  // namespace tirefit
