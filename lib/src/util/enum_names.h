#ifndef TIREFIT_SRC_UTIL_ENUM_NAMES_H_
#define TIREFIT_SRC_UTIL_ENUM_NAMES_H_

#include <initializer_list>
#include <string>

namespace tirefit {

/// The StringToX of an enum's XToString: sets *value to the candidate whose
/// name is `text` and returns true, or returns false when none is.
template <typename Enum, typename Candidates>
bool EnumFromName(const std::string& text, const Candidates& candidates,
                  const char* (*to_string)(Enum), Enum* value) {
  for (Enum candidate : candidates) {
    if (text == to_string(candidate)) {
      *value = candidate;
      return true;
    }
  }
  return false;
}

/// The same over a braced list of candidates.
template <typename Enum>
bool EnumFromName(const std::string& text, std::initializer_list<Enum> candidates,
                  const char* (*to_string)(Enum), Enum* value) {
  return EnumFromName<Enum, std::initializer_list<Enum>>(text, candidates, to_string, value);
}

}  // namespace tirefit

#endif  // TIREFIT_SRC_UTIL_ENUM_NAMES_H_
