// Small case files for the command-line tests: written into a scratch folder, returned by path.
#pragma once

#include "support/temp_dir.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace shockfrac::test {

inline std::filesystem::path write_case(const std::string& name, const std::string& yaml) {
  const auto dir = scratch_dir("cli_cases");
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".yaml");
  std::ofstream(path) << yaml;
  return path;
}

/// Ambient water on a 1D grid of `cells` cells (h = 0.05 mm), for `end`.
inline std::filesystem::path water_1d(const std::string& name, int cells, const std::string& end) {
  return write_case(name, "name: " + name + "\ngeometry: 1d\ntime: {end: " + end +
                              "}\nfluid:\n  grid: {min: [0 mm], max: [" +
                              std::to_string(cells * 0.05) +
                              " mm], h: 0.05 mm}\noutput: {every: " + end + "}\n");
}

} // namespace shockfrac::test
