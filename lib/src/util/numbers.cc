#include "util/numbers.h"

#include <charconv>
#include <cmath>

#include <fast_float/fast_float.h>

#include <glog/logging.h>

namespace tirefit {
namespace {

// fast_float's from_chars with one meaning for a too-small magnitude in every
// version: it is read as the nearest double (zero or subnormal, keeping the
// sign), as strtod does. Versions differ in whether they call that
// result_out_of_range; too large a magnitude is out of range in all of them
// and gives a non-finite *value here.
fast_float::from_chars_result FromChars(const char* begin, const char* end, double* value) {
  fast_float::from_chars_result result = fast_float::from_chars(begin, end, *value);
  if (result.ec == std::errc::result_out_of_range && std::isfinite(*value)) {
    result.ec = std::errc();
  }
  if (result.ec == std::errc::result_out_of_range) *value = HUGE_VAL;
  return result;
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

std::string FormatCount(int64_t count) {
  int64_t power = 1;
  int exponent = 0;
  while (power < count && power <= INT64_MAX / 10) {
    power *= 10;
    ++exponent;
  }
  return power == count && exponent > 1 ? "10^" + std::to_string(exponent) : std::to_string(count);
}

const char* PlainNumberEnd(const char* begin, const char* end) {
  const char* p = begin;
  if (p != end && (*p == '+' || *p == '-')) ++p;
  int digits = 0;
  while (p != end && IsDecimalDigit(*p)) ++p, ++digits;
  if (p != end && *p == '.') {
    ++p;
    while (p != end && IsDecimalDigit(*p)) ++p, ++digits;
  }
  if (digits == 0) return begin;
  if (p != end && (*p == 'e' || *p == 'E')) {
    const char* exponent = p + 1;
    if (exponent != end && (*exponent == '+' || *exponent == '-')) ++exponent;
    const char* exponent_digits = exponent;
    while (exponent != end && IsDecimalDigit(*exponent)) ++exponent;
    if (exponent != exponent_digits) p = exponent;  // "1e" ends before the 'e'
  }
  return p;
}

NumberError ParsePlainNumber(const char* begin, const char* end, double* value) {
  if (begin == end || PlainNumberEnd(begin, end) != end) return NumberError::kNotPlain;
  return ConvertPlainNumber(begin, end, value);
}

const char* ReadNumberPrefixByFastFloat(const char* number, const char* end, double* value) {
  const auto [ptr, ec] = FromChars(number, end, value);
  if (ec != std::errc() || ptr == number || !std::isfinite(*value)) return nullptr;
  return ptr;
}

NumberError ConvertPlainNumber(const char* begin, const char* end, double* value) {
  if (*begin == '+') ++begin;  // from_chars takes no plus sign
  const auto [ptr, ec] = FromChars(begin, end, value);
  CHECK(ptr == end) << "fast_float stopped inside a plain number";
  // The grammar admits no "inf" or "nan": a non-finite value overflowed.
  if (ec == std::errc::result_out_of_range || !std::isfinite(*value)) {
    return NumberError::kOutOfRange;
  }
  CHECK(ec == std::errc()) << "fast_float rejected a plain number";
  return NumberError::kNone;
}

}  // namespace tirefit
