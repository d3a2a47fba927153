// available_memory reads /proc/meminfo and the cgroup files of this process; the refusal says
// which part of the case is the large one and what to change.
#include "run/memory_preflight.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace shockfrac::run {
namespace {

constexpr double MB = 1048576.0;

std::optional<double> number_in(const std::string& file) {
  std::ifstream in(file);
  std::string word;
  if (!(in >> word) || word == "max") return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  return end != word.c_str() ? std::optional<double>(v) : std::nullopt;
}

std::optional<double> mem_available() {
  std::ifstream in("/proc/meminfo");
  for (std::string key; in >> key;) {
    double kib = 0;
    in >> kib;
    if (key == "MemAvailable:") return kib * 1024.0;
    in.ignore(256, '\n');
  }
  return std::nullopt;
}

// The cgroup of this process: "0::/path" (v2) or "N:memory:/path" (v1) in /proc/self/cgroup.
std::optional<AvailableMemory> cgroup_room() {
  std::ifstream in("/proc/self/cgroup");
  std::string v2_path, v1_path;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("0::")) v2_path = line.substr(3);
    const auto a = line.find(':'), b = line.find(':', a + 1);
    if (a != std::string::npos && b != std::string::npos) {
      std::stringstream controllers(line.substr(a + 1, b - a - 1));
      for (std::string c; std::getline(controllers, c, ',');)
        if (c == "memory") v1_path = line.substr(b + 1);
    }
  }
  for (const std::string& dir : {"/sys/fs/cgroup" + v2_path, std::string("/sys/fs/cgroup")}) {
    const auto limit = number_in(dir + "/memory.max"), used = number_in(dir + "/memory.current");
    if (limit && used) return AvailableMemory{*limit - *used, "cgroup v2 limit minus usage"};
  }
  for (const std::string& dir :
       {"/sys/fs/cgroup/memory" + v1_path, std::string("/sys/fs/cgroup/memory")}) {
    const auto limit = number_in(dir + "/memory.limit_in_bytes");
    const auto used = number_in(dir + "/memory.usage_in_bytes");
    if (limit && used && *limit < 1e18)
      return AvailableMemory{*limit - *used, "cgroup v1 limit minus usage"};
  }
  return std::nullopt;
}

std::optional<double> fake_available() {
  const char* text = std::getenv("SHOCKFRAC_FAKE_AVAILABLE_MEMORY");
  if (!text || !*text) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  const std::string unit = end;
  const double factor = unit == "GB" ? 1024 * MB : unit == "MB" ? MB : unit == "kB" ? 1024 : 1;
  if (end == text || (factor == 1 && !unit.empty()) || !(v >= 0))
    throw InputError(fmt::format("SHOCKFRAC_FAKE_AVAILABLE_MEMORY: '{}' is not a size; expected "
                                 "bytes or a number with kB, MB or GB",
                                 text));
  return v * factor;
}

} // namespace

std::optional<AvailableMemory> available_memory() {
  if (const auto fake = fake_available())
    return AvailableMemory{*fake, "SHOCKFRAC_FAKE_AVAILABLE_MEMORY"};
  std::optional<AvailableMemory> best;
  if (const auto m = mem_available()) best = AvailableMemory{*m, "MemAvailable"};
  if (const auto c = cgroup_room(); c && (!best || c->bytes < best->bytes)) best = c;
  if (best) best->bytes = std::max(0.0, best->bytes);
  return best;
}

void refuse_if_too_large(const MemoryEstimate& need, const std::optional<AvailableMemory>& free) {
  if (!free || need.case_bytes() <= free->bytes) return;
  std::string advice;
  if (need.fluid + need.coupling >= need.solid)
    advice = fmt::format("a coarser fluid.grid.h or a smaller fluid.grid.refine box ({} fluid "
                         "cells)",
                         need.fluid_cells);
  else
    advice = fmt::format("a coarser solid.h ({} solid elements)", need.solid_elements);
  throw OutOfMemory(fmt::format(
      "the case needs about {:.0f} MB beyond the program's {:.0f} MB ({}), but {:.0f} MB are "
      "available ({}); use {}, or run on a machine with more memory; --force runs anyway",
      need.case_bytes() / MB, need.program / MB, memory_line(need), free->bytes / MB, free->source,
      advice));
}

} // namespace shockfrac::run
