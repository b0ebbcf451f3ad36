#ifndef TIREFIT_SRC_NUMBERS_H_
#define TIREFIT_SRC_NUMBERS_H_

#include <string>

namespace tirefit {

/// Appends the shortest decimal text that reads back to exactly `value`.
void AppendShortest(double value, std::string* out);

/// The shortest decimal text that reads back to exactly `value`.
std::string FormatShortest(double value);

enum class NumberError { kNone, kNotPlain, kOutOfRange };

/// Parses [begin, end) when it is a plain decimal number,
/// `[+-]?(digits[.digits]|.digits)([eE][+-]?digits)?`, that fits a double.
/// Hex, "inf", "nan", inner spaces and anything else give kNotPlain; a value
/// beyond the range of a double gives kOutOfRange.
NumberError ParsePlainNumber(const char* begin, const char* end, double* value);

}  // namespace tirefit

#endif  // TIREFIT_SRC_NUMBERS_H_
