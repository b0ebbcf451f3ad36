#include "console.h"

#include <cstdio>

#include "command_line.h"

namespace tirefit::cli {

Console Console::Capturing() {
  Console console;
  console.capturing_ = true;
  return console;
}

void Console::Print(const std::string& text) {
  if (capturing_) return;
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

void Console::Say(const std::string& message) {
  if (capturing_) {
    messages_.push_back(message);
    return;
  }
  std::fprintf(stderr, "tirefit: %s\n", message.c_str());
}

int Console::Fail(const Status& status) {
  Say(status.message());
  return ExitCode(status);
}

}  // namespace tirefit::cli
