#include "util/numbers.h"

#include <charconv>
#include <cmath>
#include <cstdint>

#include <fast_float/fast_float.h>

#include <glog/logging.h>

namespace tirefit {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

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

// 10^0 to 10^22: the powers of ten a double holds exactly.
constexpr double kExactPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The common number `-?digits[.digits]` (or `-?.digits`) without an
// exponent, of at most 19 digits, whose digits m as an integer are at most
// 2^53: with k fraction digits (k <= 19) its value is m / 10^k, one
// correctly rounded division of two doubles that hold m and 10^k exactly
// (Clinger's fast path), the value fast_float gives. Sets *value and returns
// where the number ends; nullptr for anything else (fast_float reads that).
const char* ReadShortDecimal(const char* begin, const char* end, double* value) {
  const char* p = begin;
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  uint64_t m = 0;  // wraps beyond 19 digits: refused below
  const char* digits = p;
  while (p != end && IsDigit(*p)) m = 10 * m + static_cast<uint64_t>(*p++ - '0');
  std::ptrdiff_t count = p - digits;
  std::ptrdiff_t fraction = 0;
  if (p != end && *p == '.') {
    const char* first = ++p;
    while (p != end && IsDigit(*p)) m = 10 * m + static_cast<uint64_t>(*p++ - '0');
    fraction = p - first;
    count += fraction;
  }
  if (count == 0 || count > 19 || m > (uint64_t{1} << 53)) return nullptr;
  if (p != end && (*p == 'e' || *p == 'E')) return nullptr;
  const double magnitude = static_cast<double>(m) / kExactPowersOfTen[fraction];
  *value = negative ? -magnitude : magnitude;
  return p;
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
  while (p != end && IsDigit(*p)) ++p, ++digits;
  if (p != end && *p == '.') {
    ++p;
    while (p != end && IsDigit(*p)) ++p, ++digits;
  }
  if (digits == 0) return begin;
  if (p != end && (*p == 'e' || *p == 'E')) {
    const char* exponent = p + 1;
    if (exponent != end && (*exponent == '+' || *exponent == '-')) ++exponent;
    const char* exponent_digits = exponent;
    while (exponent != end && IsDigit(*exponent)) ++exponent;
    if (exponent != exponent_digits) p = exponent;  // "1e" ends before the 'e'
  }
  return p;
}

NumberError ParsePlainNumber(const char* begin, const char* end, double* value) {
  if (begin == end || PlainNumberEnd(begin, end) != end) return NumberError::kNotPlain;
  return ConvertPlainNumber(begin, end, value);
}

const char* ReadPlainNumberPrefix(const char* begin, const char* end, double* value) {
  const char* number = begin;
  if (end - number >= 2 && number[0] == '+' && (IsDigit(number[1]) || number[1] == '.')) ++number;
  if (const char* stop = ReadShortDecimal(number, end, value)) return stop;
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
