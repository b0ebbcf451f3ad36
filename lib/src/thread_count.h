#ifndef TIREFIT_SRC_THREAD_COUNT_H_
#define TIREFIT_SRC_THREAD_COUNT_H_

#include <algorithm>
#include <thread>

namespace tirefit {

/// The number of threads to use for a requested count (0: every core).
inline int ResolveThreadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace tirefit

#endif  // TIREFIT_SRC_THREAD_COUNT_H_
