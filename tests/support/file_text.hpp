// The whole content of a file as text (empty if it cannot be read), for tests that compare or
// search output files.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace shockfrac::test {

inline std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

} // namespace shockfrac::test
