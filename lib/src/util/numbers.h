#ifndef TIREFIT_SRC_UTIL_NUMBERS_H_
#define TIREFIT_SRC_UTIL_NUMBERS_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include <fast_float/fast_float.h>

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

/// 10^0 to 10^22, each held exactly by a double.
inline constexpr double kExactPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// Appends the decimal digits at `p` to *m (*m = 10^n·*m + digits), eight
/// at a time while eight are there (fast_float's SWAR step), and returns
/// where they end. *m wraps beyond 19 significant digits.
inline const char* AccumulateDigits(const char* p, const char* end, uint64_t* m) {
  while (end - p >= 8 && fast_float::is_made_of_eight_digits_fast(p)) {
    *m = *m * 100000000 + fast_float::parse_eight_digits_unrolled(p);
    p += 8;
  }
  while (p != end && IsDecimalDigit(*p)) *m = 10 * *m + static_cast<uint64_t>(*p++ - '0');
  return p;
}

/// The common number `-?digits[.digits]` (or `-?.digits`) without an
/// exponent, of at most 19 significant digits (leading zeros do not count):
/// its digits m as an integer and its k fraction digits give m·10^-k. With
/// m <= 2^53 and k <= 22, that is one correctly rounded division of two
/// doubles that hold m and 10^k exactly (Clinger's fast path); otherwise
/// fast_float's Eisel-Lemire step (compute_float) rounds m·10^-k, as its
/// from_chars does for such a number. Sets *value and returns where the
/// number ends; nullptr for anything else, and for the rare m·10^-k
/// Eisel-Lemire cannot settle (from_chars reads those).
inline const char* ReadDecimal(const char* begin, const char* end, double* value) {
  const char* p = begin;
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  const char* digits = p;
  uint64_t m = 0;
  p = AccumulateDigits(p, end, &m);
  std::ptrdiff_t count = p - digits;
  std::ptrdiff_t fraction = 0;
  if (p != end && *p == '.') {
    const char* first = ++p;
    p = AccumulateDigits(p, end, &m);
    fraction = p - first;
    count += fraction;
  }
  if (count == 0 || (p != end && (*p == 'e' || *p == 'E'))) return nullptr;
  if (count > 19) {  // at most 19 once leading zeros are skipped
    for (const char* q = digits; q != p && (*q == '0' || *q == '.'); ++q) count -= *q == '0';
    if (count > 19) return nullptr;
  }
  if (m <= (uint64_t{1} << 53) && fraction <= 22) {
    const double magnitude = static_cast<double>(m) / kExactPowersOfTen[fraction];
    *value = negative ? -magnitude : magnitude;
    return p;
  }
  const fast_float::adjusted_mantissa rounded =
      fast_float::compute_float<fast_float::binary_format<double>>(-fraction, m);
  if (rounded.power2 < 0) return nullptr;
  fast_float::to_float(negative, rounded, *value);
  return p;
}

/// ReadPlainNumberPrefix for a number ReadDecimal leaves (no '+').
const char* ReadNumberPrefixByFastFloat(const char* number, const char* end, double* value);

/// Reads the plain number at the start of [begin, end), if there is one that
/// fits a double: sets *value and returns where it ends; returns nullptr for
/// anything else (not a number, "inf"/"nan", beyond the largest double).
/// Whatever follows the number is left to the caller. One pass: a decimal
/// of at most 19 significant digits is ReadDecimal's; any other number is
/// read by fast_float, whose syntax is the plain grammar once a leading '+'
/// is stripped and non-finite results are refused. Inline: it is the CSV
/// reader's inner step.
inline const char* ReadPlainNumberPrefix(const char* begin, const char* end, double* value) {
  const char* number = begin;
  if (end - number >= 2 && number[0] == '+' && (IsDecimalDigit(number[1]) || number[1] == '.')) {
    ++number;
  }
  if (const char* stop = ReadDecimal(number, end, value)) return stop;
  return ReadNumberPrefixByFastFloat(number, end, value);
}

/// ParsePlainNumber for text already known to be a whole plain number
/// (PlainNumberEnd(begin, end) == end, begin != end).
NumberError ConvertPlainNumber(const char* begin, const char* end, double* value);

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_NUMBERS_H_
