#ifndef TIREFIT_SRC_UTIL_HUGE_PAGES_H_
#define TIREFIT_SRC_UTIL_HUGE_PAGES_H_

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tirefit {

/// `rows` zeros in a vector whose buffer the kernel is asked to back with
/// transparent huge pages (madvise MADV_HUGEPAGE, before the first touch):
/// a 10 MB column then costs a handful of page faults, not 2 500. Where
/// huge pages are off, an ordinary vector.
inline std::vector<double> ZeroColumn(size_t rows) {
  std::vector<double> column;
  column.reserve(rows);
  const uintptr_t page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(column.data()) + page - 1) / page * page;
  const uintptr_t end = reinterpret_cast<uintptr_t>(column.data() + rows) / page * page;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  column.resize(rows);
  return column;
}

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_HUGE_PAGES_H_
