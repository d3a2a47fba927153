// Provenance: build facts from the generated build_info.hpp (cmake/build_info.cmake, refreshed at
// every build), machine facts from /proc/cpuinfo, gethostname and OpenMP.
#include "run/provenance.hpp"

#include "build_info.hpp"

#include <cstdint>
#include <ctime>
#include <fmt/format.h>
#include <fstream>
#include <omp.h>
#include <unistd.h>

namespace shockfrac::run {
namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("model name") && line.find(':') != std::string::npos) {
      const auto value = line.find_first_not_of(" \t", line.find(':') + 1);
      if (value != std::string::npos) return line.substr(value);
    }
  return "unknown";
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

std::string utc_iso8601(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string fnv1a_64(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

} // namespace

nlohmann::json build_provenance() {
  return {{"version", SHOCKFRAC_VERSION},        {"commit", SHOCKFRAC_GIT_COMMIT},
          {"dirty", SHOCKFRAC_GIT_DIRTY},        {"compiler", SHOCKFRAC_COMPILER},
          {"build_type", SHOCKFRAC_BUILD_TYPE},  {"flags", SHOCKFRAC_CXX_FLAGS},
          {"simd_target", SHOCKFRAC_SIMD_TARGET}};
}

nlohmann::json provenance(const RunStart& start, std::string_view resolved_case) {
  nlohmann::json p = build_provenance();
  p["cpu"] = cpu_model();
  p["threads"] = omp_get_max_threads();
  p["host"] = host_name();
  p["start_time"] = utc_iso8601(start.time);
  p["end_time"] = utc_iso8601(std::chrono::system_clock::now());
  p["case_hash"] = "fnv1a64:" + fnv1a_64(resolved_case);
  return p;
}

std::string provenance_line(const RunStart& start) {
  return fmt::format("build {}{}, {}, {} ({}), {}; {} thread(s) on {} ({}), started {}",
                     SHOCKFRAC_GIT_COMMIT, SHOCKFRAC_GIT_DIRTY ? " (modified tree)" : "",
                     SHOCKFRAC_COMPILER, SHOCKFRAC_BUILD_TYPE, SHOCKFRAC_CXX_FLAGS,
                     SHOCKFRAC_SIMD_TARGET, omp_get_max_threads(), host_name(), cpu_model(),
                     utc_iso8601(start.time));
}

} // namespace shockfrac::run
