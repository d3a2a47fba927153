// Test support: a short coupled run that erodes, cases/validation-coarse at solid and fluid
// h = 0.2 mm to 10 us (first erosion near 6.2 us, about 150 elements by the end), in `dir`.
#pragma once

#include "io/case.hpp"
#include "run/driver.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shockfrac::test {

/// The run's overrides of the case file, output.dir aside (also in
/// scripts/regenerate_regression_reference.py, which tests/data/regression_reference.json records).
inline std::vector<std::string> eroding_run_overrides() {
  return {"solid.h=0.2 mm",     "fluid.grid.h=0.2 mm", "time.end=10 us",
          "output.every=10 us", "output.at=[]",        "output.probes=[]"};
}

inline run::RunResult eroding_coupled_run(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::vector<std::string> overrides = eroding_run_overrides();
  overrides.push_back("output.dir=" + dir.string());
  const io::CaseOptions options = io::load_case(
      std::filesystem::path(SHOCKFRAC_SOURCE_DIR) / "cases/validation-coarse.yaml", overrides);
  run::RunControl control;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  return run::run_case(options, control);
}

} // namespace shockfrac::test
