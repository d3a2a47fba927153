// A checkpoint's per-process file (physics.md 6.6): every entry of a StateArchive as one HDF5
// dataset (doubles as doubles, everything else as bytes), written under a temporary name and
// renamed when complete.
#pragma once

#include "core/state_archive.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shockfrac::io {

/// Writes `archive` to `path` (via `path`.partial). IOError naming the file on failure.
void write_state_file(const std::filesystem::path& path, const core::StateArchive& archive);

/// Reads every dataset of `path` (with `prefixes`: only those whose names start with one of
/// them). IOError naming the file when it is not a readable HDF5 file (missing, truncated,
/// damaged).
core::StateArchive read_state_file(const std::filesystem::path& path,
                                   const std::vector<std::string>& prefixes = {});

} // namespace shockfrac::io
