// Test support: the message a case text is refused with ("" when it loads), and a substring test.
#pragma once

#include "core/error.hpp"
#include "io/case.hpp"

#include <string>

namespace shockfrac::test {

inline std::string case_error(const std::string& yaml) {
  try {
    io::parse_case(yaml, "case.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

} // namespace shockfrac::test
