#include "util/parallel.h"

#include <pthread.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace tirefit {
namespace {

// The worker threads of ParallelFor, started when first needed and kept for
// the process (never destroyed: workers still waiting at exit end with it).
// Starting threads for every loop cost more than the loop on small inputs:
// the final statistics of a 1.26 M-row grid started 39 threads, a third of
// the `tirefit grid` it ended, and under jemalloc each new thread's memory
// was handed back to the kernel and faulted in again.
class ThreadPool {
 public:
  static ThreadPool& Instance() {
    static const bool registered = [] {
      // A forked child has none of the workers (nor perhaps a usable
      // mutex): it starts a pool of its own. The old one is not touched.
      pthread_atfork(nullptr, nullptr, [] { current_ = nullptr; });
      return true;
    }();
    (void)registered;
    std::lock_guard<std::mutex> lock(CreationMutex());
    if (current_ == nullptr) current_ = new ThreadPool;
    return *current_;
  }

  // part(t) for t = 0..count−1, t = 0 here, the others on the workers; this
  // thread runs queued parts (its own or another caller's) while its parts
  // are not done, so that a part may itself call Run.
  void Run(int count, const std::function<void(int)>& part) {
    Batch batch;
    batch.remaining = count - 1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (; workers_ < count - 1; ++workers_) std::thread([this] { Work(); }).detach();
      for (int t = 1; t < count; ++t) queue_.push_back({&part, t, &batch});
    }
    work_.notify_all();
    part(0);
    std::unique_lock<std::mutex> lock(mutex_);
    while (batch.remaining > 0) {
      if (queue_.empty()) {
        batch.done.wait(lock);  // its parts are running on other threads
      } else {
        RunOne(&lock);
      }
    }
  }

 private:
  struct Batch {
    int remaining = 0;  // parts not yet done, under mutex_
    std::condition_variable done;
  };
  struct Task {
    const std::function<void(int)>* part;
    int index;
    Batch* batch;
  };

  static std::mutex& CreationMutex() {
    static std::mutex mutex;
    return mutex;
  }

  // Takes the first queued task and runs it with the lock released.
  void RunOne(std::unique_lock<std::mutex>* lock) {
    const Task task = queue_.front();
    queue_.pop_front();
    lock->unlock();
    (*task.part)(task.index);
    lock->lock();
    if (--task.batch->remaining == 0) task.batch->done.notify_all();
  }

  void Work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      work_.wait(lock, [&] { return !queue_.empty(); });
      RunOne(&lock);
    }
  }

  static ThreadPool* current_;
  std::mutex mutex_;
  std::condition_variable work_;
  std::deque<Task> queue_;
  int workers_ = 0;  // started, each waiting for work or running a part
};

ThreadPool* ThreadPool::current_ = nullptr;

}  // namespace

void RunParts(int count, const std::function<void(int)>& part) {
  ThreadPool::Instance().Run(count, part);
}

}  // namespace tirefit
