#ifndef TIREFIT_APPS_BATCH_PROGRESS_H_
#define TIREFIT_APPS_BATCH_PROGRESS_H_

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace tirefit::cli {

/// A batch's progress on stderr: "[#####-----] 12/40 fits, 1 failed,
/// 3.2 s, ETA 7 s". On a terminal one line redrawn in place (at most ten
/// times a second); elsewhere (a log, a pipe) a line per tenth of the fits.
/// RowDone may be called from several threads.
class BatchProgress {
 public:
  /// `total` fits to run; nothing is shown when `show` is false or there
  /// are none.
  BatchProgress(int64_t total, bool show);

  /// One fit done; `failed` if it did not end well.
  void RowDone(bool failed);

  /// The last line, ended.
  void Finish();

 private:
  std::string Line(double seconds) const;

  const int64_t total_;
  const bool show_;
  const bool terminal_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  int64_t done_ = 0;
  int64_t failed_ = 0;
  int64_t tenths_shown_ = 0;
  double drawn_at_ = -1.0;
};

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_BATCH_PROGRESS_H_
