// Files written under a temporary name and renamed when complete (design.md 5): an interrupted
// run never leaves a half-written file that looks complete.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace shockfrac::io {

/// create_directories, or an IOError naming the folder and the reason.
void create_folder(const std::filesystem::path& dir);

/// Calls `write` on a stream to `path`.partial, then renames it to `path`. Throws IOError on
/// failure (the .partial removed, a previous `path` left as it was).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write, bool binary = false);

/// Writes `text` atomically.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

} // namespace shockfrac::io
