// Atomic file writes: write to NAME.partial, flush, rename over NAME. Failures are IOErrors
// naming the path and the operation; a failed .partial is removed, the previous NAME kept.
#include "io/atomic_file.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>

namespace shockfrac::io {

void create_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw IOError(fmt::format("cannot create the folder '{}': {}", dir.string(), ec.message()));
}

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write, bool binary) {
  if (path.has_parent_path()) create_folder(path.parent_path());
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    std::ofstream out(partial, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out)
      throw IOError(
          fmt::format("cannot open '{}' for writing: {}", partial.string(), std::strerror(errno)));
    write(out);
    out.flush();
    if (!out) {
      const int error = errno;
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw IOError(fmt::format("writing '{}' failed: {} (disk full?)", partial.string(),
                                std::strerror(error)));
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec)
    throw IOError(fmt::format("cannot rename '{}' to '{}': {}", partial.string(), path.string(),
                              ec.message()));
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  write_atomically(path, [&](std::ostream& out) { out << text; });
}

} // namespace shockfrac::io
