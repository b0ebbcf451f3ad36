#ifndef TIREFIT_SRC_UTIL_HUGE_PAGES_H_
#define TIREFIT_SRC_UTIL_HUGE_PAGES_H_

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tirefit {

/// An empty vector with room for `capacity` values, whose buffer the kernel
/// is asked to back with transparent huge pages (madvise MADV_HUGEPAGE,
/// before the first touch): a 10 MB column then costs a handful of page
/// faults, not 2 500. Where huge pages are off, an ordinary vector. Values
/// are appended (push_back), so nothing is written twice.
inline std::vector<double> ReservedColumn(size_t capacity) {
  std::vector<double> column;
  column.reserve(capacity);
  const uintptr_t page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(column.data()) + page - 1) / page * page;
  const uintptr_t end = reinterpret_cast<uintptr_t>(column.data() + capacity) / page * page;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  return column;
}

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_HUGE_PAGES_H_
