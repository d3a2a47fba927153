// Atomic file writes: write to NAME.partial, flush, rename over NAME.
#include "io/atomic_file.hpp"

#include "core/error.hpp"

#include <fmt/format.h>
#include <fstream>

namespace shockfrac::io {

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write, bool binary) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    std::ofstream out(partial, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw Error(fmt::format("cannot open '{}' for writing", partial.string()));
    write(out);
    out.flush();
    if (!out) throw Error(fmt::format("writing '{}' failed (disk full?)", partial.string()));
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec)
    throw Error(fmt::format("cannot rename '{}' to '{}': {}", partial.string(), path.string(),
                            ec.message()));
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  write_atomically(path, [&](std::ostream& out) { out << text; });
}

} // namespace shockfrac::io
