// HDF5 (C API) writing and reading of a checkpoint's per-process file.
#include "io/checkpoint_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <hdf5.h>
#include <memory>
#include <string>
#include <vector>

namespace shockfrac::io {
namespace {

namespace fs = std::filesystem;

/// An HDF5 identifier closed by `close` when it goes out of scope.
struct Handle {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id >= 0 && close) close(id);
  }
  bool ok() const { return id >= 0; }
};

/// HDF5 prints its error stack by default; shockfrac reports its own message instead.
void silence_hdf5() {
  static const bool done = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
  (void)done;
}

void write_entry(hid_t file, const std::string& name, const core::StateArchive::Entry& e,
                 const fs::path& path) {
  const hid_t type = e.real ? H5T_NATIVE_DOUBLE : H5T_NATIVE_UINT8;
  const hsize_t n = e.real ? e.bytes.size() / sizeof(double) : e.bytes.size();
  Handle space(n == 0 ? H5Screate(H5S_NULL) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle set(space.ok() ? H5Dcreate2(file, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT,
                                     H5P_DEFAULT)
                        : -1,
             H5Dclose);
  if (!set.ok() ||
      (n > 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, e.bytes.data()) < 0))
    throw IOError(fmt::format("writing the checkpoint entry '{}' to '{}' failed (disk full?)", name,
                              path.string()));
}

core::StateArchive::Entry read_entry(hid_t file, const std::string& name, const fs::path& path) {
  auto bad = [&](const char* what) {
    return IOError(fmt::format("checkpoint '{}' is damaged or truncated: {} of entry '{}'",
                               path.string(), what, name));
  };
  Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw bad("cannot open the dataset");
  Handle type(H5Dget_type(set.id), H5Tclose);
  Handle space(H5Dget_space(set.id), H5Sclose);
  if (!type.ok() || !space.ok()) throw bad("cannot read the type or size");
  core::StateArchive::Entry e;
  e.real = H5Tget_class(type.id) == H5T_FLOAT;
  const hid_t memory = e.real ? H5T_NATIVE_DOUBLE : H5T_NATIVE_UINT8;
  if (H5Sget_simple_extent_type(space.id) == H5S_NULL) return e;
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  if (n < 0) throw bad("cannot read the size");
  e.bytes.resize(std::size_t(n) * (e.real ? sizeof(double) : 1));
  if (n > 0 && H5Dread(set.id, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, e.bytes.data()) < 0)
    throw bad("cannot read the data");
  return e;
}

} // namespace

void write_state_file(const fs::path& path, const core::StateArchive& archive) {
  silence_hdf5();
  fs::path partial = path;
  partial += ".partial";
  {
    Handle file(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok())
      throw IOError(fmt::format("cannot create the checkpoint file '{}'", partial.string()));
    for (const auto& [name, entry] : archive.entries()) write_entry(file.id, name, entry, partial);
    if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0)
      throw IOError(fmt::format("writing the checkpoint file '{}' failed", partial.string()));
  }
  std::error_code ec;
  fs::rename(partial, path, ec);
  if (ec)
    throw IOError(fmt::format("cannot rename '{}' to '{}': {}", partial.string(), path.string(),
                              ec.message()));
}

core::StateArchive read_state_file(const fs::path& path, const std::vector<std::string>& prefixes) {
  silence_hdf5();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw IOError(fmt::format("checkpoint file '{}' is missing", path.string()));
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok())
    throw IOError(fmt::format("checkpoint '{}' is not a readable HDF5 file (truncated or damaged)",
                              path.string()));
  H5G_info_t info{};
  if (H5Gget_info(file.id, &info) < 0)
    throw IOError(
        fmt::format("checkpoint '{}' is damaged: cannot list its datasets", path.string()));
  core::StateArchive archive;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size =
        H5Lget_name_by_idx(file.id, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (size < 0)
      throw IOError(fmt::format("checkpoint '{}' is damaged: cannot read the name of dataset {}",
                                path.string(), i));
    std::string name(std::size_t(size), '\0');
    H5Lget_name_by_idx(file.id, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1,
                       H5P_DEFAULT);
    const bool wanted = prefixes.empty() ||
                        std::any_of(prefixes.begin(), prefixes.end(), [&](const std::string& p) {
                          return name.compare(0, p.size(), p) == 0;
                        });
    if (wanted) archive.put_entry(name, read_entry(file.id, name, path));
  }
  return archive;
}

} // namespace shockfrac::io
