#ifndef TIREFIT_SRC_UTIL_NUMBERS_H_
#define TIREFIT_SRC_UTIL_NUMBERS_H_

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

/// Reads the plain number at the start of [begin, end), if there is one that
/// fits a double: sets *value and returns where it ends; returns nullptr for
/// anything else (not a number, "inf"/"nan", beyond the largest double).
/// Whatever follows the number is left to the caller. One pass: a short
/// decimal without an exponent (at most 2^53 as an integer, at most 22
/// fraction digits) is m / 10^k, exactly; any other number is read by
/// fast_float, whose syntax is the plain grammar once a leading '+' is
/// stripped and non-finite results are refused.
const char* ReadPlainNumberPrefix(const char* begin, const char* end, double* value);

/// ParsePlainNumber for text already known to be a whole plain number
/// (PlainNumberEnd(begin, end) == end, begin != end).
NumberError ConvertPlainNumber(const char* begin, const char* end, double* value);

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_NUMBERS_H_
