// Tests of ParallelFor and the worker threads it runs its parts on
// (util/parallel.h, util/thread_pool.cc): every index once, parts that run
// parts, several callers at once, more parts than cores, and a forked
// child, which has none of its parent's workers.

#include "util/parallel.h"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <numeric>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace tirefit {
namespace {

// Σ i over [0, n) by ParallelFor with `threads` parts, each part's sum
// stored by its index; checks the parts tile [0, n) in order.
int64_t SumByParts(int threads, int64_t n) {
  const int parts = static_cast<int>(std::max<int64_t>(1, std::min<int64_t>(threads, n)));
  std::vector<int64_t> sums(static_cast<size_t>(parts), -1);
  std::vector<std::pair<int64_t, int64_t>> ranges(static_cast<size_t>(parts));
  ParallelFor(threads, n, [&](int t, int64_t begin, int64_t end) {
    int64_t sum = 0;
    for (int64_t i = begin; i < end; ++i) sum += i;
    sums[static_cast<size_t>(t)] = sum;
    ranges[static_cast<size_t>(t)] = {begin, end};
  });
  int64_t next = 0;
  for (const auto& [begin, end] : ranges) {
    EXPECT_EQ(begin, next);
    next = end;
  }
  EXPECT_EQ(next, n);
  return std::accumulate(sums.begin(), sums.end(), int64_t{0});
}

TEST(ParallelForTest, EveryIndexOnceInContiguousParts) {
  for (int threads : {1, 2, 3, 16}) {
    for (int64_t n : {1, 2, 5, 1000, 100001}) {
      EXPECT_EQ(SumByParts(threads, n), n * (n - 1) / 2) << threads << " threads, n = " << n;
    }
  }
}

TEST(ParallelForTest, APartMayRunPartsOfItsOwn) {
  // Three levels, more parts than cores at each: a caller waiting for its
  // parts runs queued ones, so the nesting cannot deadlock.
  std::atomic<int64_t> total{0};
  ParallelFor(4, 4, [&](int, int64_t, int64_t) {
    ParallelFor(3, 3, [&](int, int64_t, int64_t) { total += SumByParts(5, 100); });
  });
  EXPECT_EQ(total.load(), 12 * 4950);
}

TEST(ParallelForTest, SeveralCallersAtOnce) {
  std::vector<std::thread> callers;
  std::atomic<int> wrong{0};
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&wrong, c] {
      for (int round = 0; round < 300; ++round) {
        const int64_t n = 50 + 7 * round + c;
        if (SumByParts(2 + (round + c) % 3, n) != n * (n - 1) / 2) ++wrong;
      }
    });
  }
  for (std::thread& caller : callers) caller.join();
  EXPECT_EQ(wrong.load(), 0);
}

TEST(ParallelForTest, AForkedChildRunsItsOwnParts) {
  ASSERT_EQ(SumByParts(2, 1000), 499500);  // the parent's workers exist
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(20);  // a hang fails the test rather than blocking it
    _exit(SumByParts(2, 1000) == 499500 && SumByParts(8, 77) == 2926 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child did not exit (signal " << WTERMSIG(status) << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace tirefit
