#ifndef TIREFIT_APPS_WRITTEN_FILES_H_
#define TIREFIT_APPS_WRITTEN_FILES_H_

#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace tirefit::cli {

/// The files a batch's rows have written unsynced (FileSync::kLater), from
/// every worker thread, for one SyncFileSystems once the rows have run:
/// one flush of the disk instead of two fsyncs a file.
class WrittenFiles {
 public:
  void Add(const std::vector<std::string>& paths) {
    if (paths.empty()) return;  // most rows of a programme write nothing
    std::lock_guard<std::mutex> lock(mutex_);
    paths_.insert(paths_.end(), paths.begin(), paths.end());
  }
  std::vector<std::string> paths() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return paths_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> paths_;
};

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_WRITTEN_FILES_H_
