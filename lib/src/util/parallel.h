#ifndef TIREFIT_SRC_UTIL_PARALLEL_H_
#define TIREFIT_SRC_UTIL_PARALLEL_H_

#include <algorithm>
#include <cstdint>
#include <functional>
#include <thread>

namespace tirefit {

/// The number of threads to use for a requested count (0: every core).
inline int ResolveThreadCount(int requested) {
  if (requested > 0) return requested;
  // glibc reads /sys for hardware_concurrency on every call: once a process.
  static const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return cores;
}

/// Threads for `work` units: at most `requested` (0: every core), and no
/// more than give each `min_work_per_thread` units; at least 1.
inline int ThreadsFor(int requested, int64_t work, int64_t min_work_per_thread) {
  const int64_t useful = std::max<int64_t>(1, work / min_work_per_thread);
  return static_cast<int>(std::min<int64_t>(ResolveThreadCount(requested), useful));
}

/// Runs part(t) for t = 0..count−1 (count ≥ 2): t = 0 on the calling thread,
/// the others on worker threads started once a process (thread_pool.cc), as
/// many as the largest count asked for less one. While its parts run
/// elsewhere the calling thread runs queued parts, its own or another
/// caller's, so a part may itself run parts. Returns when all are done.
void RunParts(int count, const std::function<void(int)>& part);

/// Runs work(t, begin, end) for t = 0..T−1 over contiguous, nearly equal
/// parts of [0, n), T = min(num_threads, n) (at least 1), thread 0 on the
/// calling thread, the others on RunParts' workers. Returns when all parts
/// are done.
template <typename Work>
void ParallelFor(int num_threads, int64_t n, const Work& work) {
  const int threads = static_cast<int>(std::max<int64_t>(1, std::min<int64_t>(num_threads, n)));
  if (threads == 1) {
    work(0, int64_t{0}, n);
    return;
  }
  RunParts(threads, [&work, n, threads](int t) { work(t, n * t / threads, n * (t + 1) / threads); });
}

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_PARALLEL_H_
