#include "numbers.h"

#include <charconv>

#include <glog/logging.h>

namespace tirefit {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

bool IsPlainNumber(const char* begin, const char* end) {
  const char* p = begin;
  if (p != end && (*p == '+' || *p == '-')) ++p;
  int digits = 0;
  while (p != end && IsDigit(*p)) ++p, ++digits;
  if (p != end && *p == '.') {
    ++p;
    while (p != end && IsDigit(*p)) ++p, ++digits;
  }
  if (digits == 0) return false;
  if (p != end && (*p == 'e' || *p == 'E')) {
    ++p;
    if (p != end && (*p == '+' || *p == '-')) ++p;
    int exponent_digits = 0;
    while (p != end && IsDigit(*p)) ++p, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return p == end;
}

}  // namespace

void AppendShortest(double value, std::string* out) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  CHECK(ec == std::errc()) << "to_chars failed";
  out->append(buffer, end);
}

std::string FormatShortest(double value) {
  std::string out;
  AppendShortest(value, &out);
  return out;
}

NumberError ParsePlainNumber(const char* begin, const char* end, double* value) {
  if (!IsPlainNumber(begin, end)) return NumberError::kNotPlain;
  if (*begin == '+') ++begin;  // from_chars takes no plus sign
  const auto [ptr, ec] = std::from_chars(begin, end, *value);
  if (ec == std::errc::result_out_of_range) return NumberError::kOutOfRange;
  CHECK(ec == std::errc() && ptr == end) << "from_chars rejected a plain number";
  return NumberError::kNone;
}

}  // namespace tirefit
