// A scratch folder per test process: ctest runs test processes concurrently, so folders that
// outlive one test are keyed by the process id.
#pragma once

#include <filesystem>
#include <string>
#include <unistd.h>

namespace shockfrac::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  return std::filesystem::temp_directory_path() / "shockfrac_tests" / std::to_string(::getpid()) /
         name;
}

} // namespace shockfrac::test
