#ifndef TIREFIT_SRC_UTIL_NUMBERS_H_
#define TIREFIT_SRC_UTIL_NUMBERS_H_

#include <cstddef>
#include <cstdint>
#include <string>

namespace tirefit {

/// Appends the shortest decimal text that reads back to exactly `value`.
void AppendShortest(double value, std::string* out);

/// The shortest decimal text that reads back to exactly `value`.
std::string FormatShortest(double value);

/// A count for messages: "10^7" for a power of ten above 10, else the
/// number.
std::string FormatCount(int64_t count);

enum class NumberError { kNone, kNotPlain, kOutOfRange };

/// The end of the longest prefix of [begin, end) that is a plain decimal
/// number, `[+-]?(digits[.[digits]]|.digits)([eE][+-]?digits)?`; `begin`
/// when there is none.
const char* PlainNumberEnd(const char* begin, const char* end);

/// Parses [begin, end) when it is a plain decimal number (above) that fits a
/// double, correctly rounded (fast_float; a value below the smallest
/// subnormal rounds to 0). Hex, "inf", "nan", inner spaces and anything else
/// give kNotPlain; a value beyond the largest double gives kOutOfRange.
NumberError ParsePlainNumber(const char* begin, const char* end, double* value);

inline bool IsDecimalDigit(char c) { return c >= '0' && c <= '9'; }

/// 10^0 to 10^19, each held exactly by a double (as are powers up to 10^22).
inline constexpr double kExactPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,
                                               1e7,  1e8,  1e9,  1e10, 1e11, 1e12, 1e13,
                                               1e14, 1e15, 1e16, 1e17, 1e18, 1e19};

/// The common number `-?digits[.digits]` (or `-?.digits`) without an
/// exponent, of at most 19 digits, whose digits m as an integer are at most
/// 2^53: with k fraction digits (k <= 19) its value is m / 10^k, one
/// correctly rounded division of two doubles that hold m and 10^k exactly
/// (Clinger's fast path), the value fast_float gives. Sets *value and returns
/// where the number ends; nullptr for anything else (fast_float reads that).
inline const char* ReadShortDecimal(const char* begin, const char* end, double* value) {
  const char* p = begin;
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  uint64_t m = 0;  // wraps beyond 19 digits: refused below
  const char* digits = p;
  while (p != end && IsDecimalDigit(*p)) m = 10 * m + static_cast<uint64_t>(*p++ - '0');
  std::ptrdiff_t count = p - digits;
  std::ptrdiff_t fraction = 0;
  if (p != end && *p == '.') {
    const char* first = ++p;
    while (p != end && IsDecimalDigit(*p)) m = 10 * m + static_cast<uint64_t>(*p++ - '0');
    fraction = p - first;
    count += fraction;
  }
  if (count == 0 || count > 19 || m > (uint64_t{1} << 53)) return nullptr;
  if (p != end && (*p == 'e' || *p == 'E')) return nullptr;
  const double magnitude = static_cast<double>(m) / kExactPowersOfTen[fraction];
  *value = negative ? -magnitude : magnitude;
  return p;
}

/// ReadPlainNumberPrefix for a number ReadShortDecimal leaves (no '+').
const char* ReadNumberPrefixByFastFloat(const char* number, const char* end, double* value);

/// Reads the plain number at the start of [begin, end), if there is one that
/// fits a double: sets *value and returns where it ends; returns nullptr for
/// anything else (not a number, "inf"/"nan", beyond the largest double).
/// Whatever follows the number is left to the caller. One pass: a short
/// decimal (ReadShortDecimal) is m / 10^k, exactly; any other number is
/// read by fast_float, whose syntax is the plain grammar once a leading '+'
/// is stripped and non-finite results are refused. Inline: it is the CSV
/// reader's inner step.
inline const char* ReadPlainNumberPrefix(const char* begin, const char* end, double* value) {
  const char* number = begin;
  if (end - number >= 2 && number[0] == '+' && (IsDecimalDigit(number[1]) || number[1] == '.')) {
    ++number;
  }
  if (const char* stop = ReadShortDecimal(number, end, value)) return stop;
  return ReadNumberPrefixByFastFloat(number, end, value);
}

/// ParsePlainNumber for text already known to be a whole plain number
/// (PlainNumberEnd(begin, end) == end, begin != end).
NumberError ConvertPlainNumber(const char* begin, const char* end, double* value);

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_NUMBERS_H_
