// Where a result comes from (issue 19): the build (commit, dirty tree, compiler, flags, SIMD
// target) and the run (CPU, threads, host, start and end time, hash of case.resolved.yaml).
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace shockfrac::run {

/// The build part, also printed by `shockfrac version --json`.
nlohmann::json build_provenance();

struct RunStart {
  std::chrono::system_clock::time_point time = std::chrono::system_clock::now();
};
inline RunStart run_start() {
  return {};
}

/// summary.json's provenance block: the build part plus the machine, threads, times and the
/// FNV-1a hash of the resolved case text.
nlohmann::json provenance(const RunStart& start, std::string_view resolved_case);

/// One log line: commit, compiler, build type, CPU, threads, host.
std::string provenance_line(const RunStart& start);

} // namespace shockfrac::run
