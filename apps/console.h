#ifndef TIREFIT_APPS_CONSOLE_H_
#define TIREFIT_APPS_CONSOLE_H_

#include <string>
#include <vector>

#include "tirefit/status.h"

namespace tirefit::cli {

/// Where a command's report and messages go: stdout and stderr, or, for a
/// row of `tirefit batch`, nowhere but the messages kept for the row's line
/// of the summary (a batch prints its summary, not each fit's report). One
/// per run; not shared between threads.
class Console {
 public:
  /// Writes through to stdout and stderr.
  Console() = default;

  /// Drops the report and keeps the messages (messages()).
  static Console Capturing();

  /// The report, on stdout.
  void Print(const std::string& text);

  /// "tirefit: MESSAGE" on stderr: a warning, a note or why a run failed.
  void Say(const std::string& message);

  /// Says the status's message; returns its exit code (ExitCode).
  int Fail(const Status& status);

  /// Whether the report is dropped (a batch's row): no need to format it.
  bool capturing() const { return capturing_; }

  /// What Say was given, in order, when capturing; else empty.
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  bool capturing_ = false;
  std::vector<std::string> messages_;
};

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_CONSOLE_H_
