// The memory preflight of `shockfrac run` (issue 19): the estimate against what this process can
// still get, before any large allocation.
#pragma once

#include "run/memory_estimate.hpp"

#include <optional>
#include <string>

namespace shockfrac::run {

struct AvailableMemory {
  double bytes = 0;
  std::string source; // "MemAvailable", "cgroup v2 limit", ... or the test hook
};

/// The smaller of /proc/meminfo's MemAvailable and the cgroup (v2, else v1) limit minus its
/// usage; nullopt when neither can be read. Test hook: SHOCKFRAC_FAKE_AVAILABLE_MEMORY (bytes,
/// or a number with kB, MB or GB) replaces both.
std::optional<AvailableMemory> available_memory();

/// Throws OutOfMemory, naming the estimate, what is available and the keys to change, when the
/// case adds more than is available.
void refuse_if_too_large(const MemoryEstimate& need, const std::optional<AvailableMemory>& free);

} // namespace shockfrac::run
