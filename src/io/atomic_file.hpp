// Files written under a temporary name and renamed when complete (design.md 5): an interrupted
// run never leaves a half-written file that looks complete.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace shockfrac::io {

/// Calls `write` on a stream to `path`.partial, then renames it to `path`. Throws Error on failure.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write, bool binary = false);

/// Writes `text` atomically.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

} // namespace shockfrac::io
