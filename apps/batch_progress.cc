#include "batch_progress.h"

#include <unistd.h>

#include <cstdio>

namespace tirefit::cli {

BatchProgress::BatchProgress(int64_t total, bool show)
    : total_(total), show_(show && total > 0), terminal_(isatty(STDERR_FILENO) == 1) {}

std::string BatchProgress::Line(double seconds) const {
  constexpr int kWidth = 20;
  const int filled = static_cast<int>(kWidth * done_ / total_);
  std::string line = "tirefit: batch: [" + std::string(static_cast<size_t>(filled), '#') +
                     std::string(static_cast<size_t>(kWidth - filled), '-') + "] " +
                     std::to_string(done_) + "/" + std::to_string(total_) + " fits, " +
                     std::to_string(failed_) + " failed, ";
  char time[64];
  std::snprintf(time, sizeof(time), "%.1f s", seconds);
  line += time;
  if (done_ > 0 && done_ < total_) {
    const double eta = seconds / static_cast<double>(done_) * static_cast<double>(total_ - done_);
    std::snprintf(time, sizeof(time), ", ETA %.1f s", eta);
    line += time;
  }
  return line;
}

void BatchProgress::RowDone(bool failed) {
  if (!show_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  failed_ += failed ? 1 : 0;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) {
    if (seconds - drawn_at_ < 0.1 && done_ < total_) return;
    drawn_at_ = seconds;
    std::fprintf(stderr, "\r%s\033[K", Line(seconds).c_str());
  } else {
    const int64_t tenths = 10 * done_ / total_;
    if (tenths == tenths_shown_) return;
    tenths_shown_ = tenths;
    std::fprintf(stderr, "%s\n", Line(seconds).c_str());
  }
  std::fflush(stderr);
}

void BatchProgress::Finish() {
  if (!show_ || !terminal_) return;
  std::fputc('\n', stderr);
}

}  // namespace tirefit::cli
