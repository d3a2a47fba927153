// Checkpoint scheduling, files and checks (physics.md 6.6).
#include "run/checkpoints.hpp"

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"
#include "io/checkpoint_file.hpp"
#include "io/run_inputs.hpp"
#include "par/communicator.hpp"
#include "run/provenance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <omp.h>
#include <regex>

namespace shockfrac::run {
namespace {

namespace fs = std::filesystem;

std::string hex(std::uint64_t h) {
  return fmt::format("fnv1a64:{:016x}", h);
}

fs::path manifest_path(const fs::path& dir, int index) {
  return dir / fmt::format("checkpoint_{:04d}.json", index);
}

/// The file of checkpoint `index` that rank `rank` writes.
std::string state_file_name(int index, int rank) {
  return fmt::format("checkpoint_{:04d}.rank{:04d}.h5", index, rank);
}

/// A 64-bit digest as two doubles that hold its halves exactly (par gathers doubles), and back.
std::array<double, 2> halves(std::uint64_t h) {
  return {double(h >> 32), double(h & 0xffffffffu)};
}
std::uint64_t joined(double high, double low) {
  return (std::uint64_t(high) << 32) | std::uint64_t(low);
}

/// FNV-1a of a whole file, with its size; IOError naming it when it cannot be read.
std::pair<std::uint64_t, std::uintmax_t> file_digest(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IOError(fmt::format("cannot read the checkpoint file '{}'", path.string()));
  std::uint64_t h = 14695981039346656037ull;
  std::uintmax_t size = 0;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    const auto n = std::size_t(in.gcount());
    h = core::fnv1a_64({reinterpret_cast<const std::uint8_t*>(buffer.data()), n}, h);
    size += n;
  }
  return {h, size};
}

/// Checkpoint numbers of the files in `dir` named like `name` (the number its first group),
/// ascending.
std::vector<int> numbered_files(const fs::path& dir, const std::regex& name) {
  std::vector<int> found;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (std::regex_match(file, m, name)) found.push_back(std::stoi(m[1]));
  }
  std::sort(found.begin(), found.end());
  return found;
}

/// Checkpoint numbers that have a manifest in `dir`, ascending.
std::vector<int> manifests(const fs::path& dir) {
  static const std::regex name(R"(checkpoint_(\d{4,})\.json)");
  return numbered_files(dir, name);
}

/// Checkpoint numbers that have a state file of `rank` in `dir`, ascending.
std::vector<int> state_files(const fs::path& dir, int rank) {
  return numbered_files(dir,
                        std::regex(fmt::format(R"(checkpoint_(\d{{4,}})\.rank{:04d}\.h5)", rank)));
}

/// The manifest's entries of checkpoint `index` from every rank's six gathered values: file
/// size, the file's and the data's checksums (halves), the archive's bytes.
nlohmann::json file_entries(const std::vector<double>& gathered, int index) {
  nlohmann::json files = nlohmann::json::array();
  for (std::size_t r = 0; 6 * r < gathered.size(); ++r) {
    const double* d = gathered.data() + 6 * r;
    files.push_back({{"rank", r},
                     {"file", state_file_name(index, int(r))},
                     {"bytes", std::uintmax_t(d[0])},
                     {"file_checksum", hex(joined(d[1], d[2]))},
                     {"data_checksum", hex(joined(d[3], d[4]))}});
  }
  return files;
}

/// The manifest's "solid" block (design.md 6): how the ranks' files hold the solid.
nlohmann::json solid_block(const SolidLayout& solid) {
  nlohmann::json block = {{"layout", solid.kind}};
  if (!solid.shared.empty()) block["shared"] = {{"entries", solid.shared}, {"file_of_rank", 0}};
  if (!solid.partition.empty()) block["partition"] = solid.partition;
  return block;
}

/// A layout as a phrase for messages.
std::string layout_text(const std::string& kind, const std::string& partition) {
  if (kind == "replicated") return "replicated (every rank steps the whole solid)";
  if (kind == "partitioned") return fmt::format("partitioned (partition {})", partition);
  if (kind == "whole") return "whole (one rank)";
  return kind.empty() ? "absent" : kind;
}

/// The state file of a manifest entry in `dir`, its size and checksum checked: IOError naming it
/// when it is truncated or damaged.
fs::path checked_state_file(const fs::path& dir, const nlohmann::json& entry) {
  const fs::path file = dir / entry.value("file", "");
  const auto [file_hash, bytes] = file_digest(file);
  if (bytes != entry.value("bytes", std::uintmax_t(0)))
    throw IOError(fmt::format("checkpoint file '{}' is truncated or damaged: {} bytes, its "
                              "manifest says {}",
                              file.string(), bytes, entry.value("bytes", std::uintmax_t(0))));
  if (hex(file_hash) != entry.value("file_checksum", ""))
    throw IOError(fmt::format("checkpoint file '{}' is damaged: checksum {}, its manifest says {}",
                              file.string(), hex(file_hash), entry.value("file_checksum", "")));
  return file;
}

/// The manifest's entry of rank `rank`'s file: IOError when it lists none.
const nlohmann::json& file_entry(const nlohmann::json& manifest, int rank,
                                 const std::string& where) {
  for (const auto& e : manifest["files"])
    if (e.value("rank", -1) == rank) return e;
  throw IOError(
      fmt::format("checkpoint manifest '{}' is damaged: it lists no file of rank {}", where, rank));
}

/// "1 rank" or "N ranks".
std::string rank_count(int n) {
  return fmt::format("{} rank{}", n, n == 1 ? "" : "s");
}

} // namespace

std::string checkpoint_case_hash(const io::CaseOptions& options) {
  io::CaseOptions c = io::with_run_inputs(options);
  c.time.end = 1.0;
  c.output = io::OutputOptions{};
  c.output.dir = "";
  const std::string text = io::resolved_case_yaml(c);
  return hex(core::fnv1a_64({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}));
}

Checkpoints::Checkpoints(const io::CheckpointOptions& options, fs::path run_dir,
                         std::string case_hash, int next_index, nlohmann::json decomposition)
    : options_(options), dir_(std::move(run_dir) / "checkpoint"), case_hash_(std::move(case_hash)),
      decomposition_(std::move(decomposition)), next_index_(next_index), next_time_(options.every),
      last_write_(std::chrono::steady_clock::now()) {}

bool Checkpoints::due(double t) const {
  if (options_.every > 0 && t + 1e-9 * next_time_ >= next_time_) return true;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_write_).count();
  return options_.wall > 0 && wall >= options_.wall;
}

void Checkpoints::resume_after(double t) {
  if (options_.every > 0) next_time_ = options_.every * (std::floor(t / options_.every + 1e-9) + 1);
}

Checkpoints::Written Checkpoints::write(core::StateArchive archive, double t, long step, int shot,
                                        const SolidLayout& solid) {
  const par::Communicator& world = par::Communicator::world();
  const int rank = world.rank(), ranks = world.size();
  if (rank != 0) // design.md 6: rank 0's file holds the replicated solid for every rank
    for (const std::string& prefix : solid.shared) archive.erase_prefix(prefix);
  io::create_folder(dir_);
  const int index = next_index_++;
  const fs::path file = dir_ / state_file_name(index, rank);
  io::write_state_file(file, archive);
  const auto [file_hash, bytes] = file_digest(file);
  double archive_bytes = 0;
  for (const auto& [name, entry] : archive.entries()) archive_bytes += double(entry.bytes.size());
  // design.md 6: rank 0 receives every rank's digests once that rank's file is complete, then
  // writes the manifest (last: the checkpoint is complete).
  const auto [file_hi, file_lo] = halves(file_hash);
  const auto [data_hi, data_lo] = halves(archive.digest());
  const std::array<double, 6> mine{double(bytes), file_hi, file_lo,
                                   data_hi,       data_lo, archive_bytes};
  const std::vector<double> all = world.gather(mine);
  const fs::path path = manifest_path(dir_, index);
  Written written{path, 0};
  if (world.root()) {
    for (int r = 0; r < ranks; ++r) written.bytes += all[6 * std::size_t(r) + 5];
    nlohmann::json manifest = {{"format", "shockfrac checkpoint"},
                               {"format_version", checkpoint_format_version},
                               {"shockfrac_version", SHOCKFRAC_VERSION},
                               {"build", build_provenance()},
                               {"case_hash", case_hash_},
                               {"index", index},
                               {"time", t},
                               {"step", step},
                               {"shot", shot},
                               {"threads", omp_get_max_threads()},
                               {"ranks", ranks},
                               {"files", file_entries(all, index)}};
    if (!decomposition_.is_null()) manifest["decomposition"] = decomposition_;
    if (!solid.kind.empty()) manifest["solid"] = solid_block(solid);
    io::write_text_atomically(path, manifest.dump(2) + "\n");
    for (const int old : manifests(dir_))
      if (old < index - 1) {
        std::error_code ec;
        fs::remove(manifest_path(dir_, old), ec);
      }
  }
  for (const int old : state_files(dir_, rank)) // each rank its own files
    if (old < index - 1) {
      std::error_code ec;
      fs::remove(dir_ / state_file_name(old, rank), ec);
    }
  last_write_ = std::chrono::steady_clock::now();
  resume_after(t);
  return written;
}

std::string build_difference(const nlohmann::json& manifest) {
  // The state is read by name and size, so another build restarts; bit for bit only the same.
  if (!manifest.contains("build")) return "the checkpoint does not record the build that wrote it";
  const nlohmann::json& written = manifest["build"];
  const nlohmann::json now = build_provenance();
  std::string differs;
  for (const auto& [key, value] : now.items())
    if (written.value(key, nlohmann::json()) != value)
      differs += fmt::format("{}{} {} (now {})", differs.empty() ? "" : ", ", key,
                             written.value(key, nlohmann::json()).dump(), value.dump());
  return differs.empty() ? "" : "the checkpoint was written by another build: " + differs;
}

LoadedCheckpoint load_latest_checkpoint(const fs::path& run_dir, const std::string& case_hash,
                                        int threads, int ranks, int rank,
                                        const nlohmann::json& decomposition) {
  const fs::path dir = run_dir / "checkpoint";
  const std::vector<int> found = manifests(dir);
  if (found.empty())
    throw InputError(fmt::format("--restart: '{}' holds no complete checkpoint (no {})",
                                 run_dir.string(), (dir / "checkpoint_NNNN.json").string()));
  LoadedCheckpoint c;
  c.index = found.back();
  c.manifest_path = manifest_path(dir, c.index);
  const std::string where = c.manifest_path.string();
  {
    std::ifstream in(c.manifest_path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    c.manifest = nlohmann::json::parse(text, nullptr, false);
  }
  if (c.manifest.is_discarded() || !c.manifest.is_object() || !c.manifest.contains("files"))
    throw IOError(
        fmt::format("checkpoint manifest '{}' is damaged (not the JSON shockfrac writes)", where));
  const auto& m = c.manifest;
  if (m.value("format_version", -1) != checkpoint_format_version)
    throw InputError(fmt::format("checkpoint '{}' has format version {}; this shockfrac reads "
                                 "version {}",
                                 where, m.value("format_version", -1), checkpoint_format_version));
  if (m.value("case_hash", "") != case_hash)
    throw InputError(fmt::format("checkpoint '{}' belongs to another case (case hash {}, this "
                                 "case {}); a restart may change only time.end and output.*",
                                 where, m.value("case_hash", ""), case_hash));
  if (m.value("threads", -1) != threads)
    throw InputError(fmt::format("checkpoint '{}' was written with {} threads, this run has {}: "
                                 "set OMP_NUM_THREADS={} (a bit-for-bit restart needs the same "
                                 "thread count)",
                                 where, m.value("threads", -1), threads, m.value("threads", -1)));
  const int written_ranks = m.value("ranks", 1);
  if (written_ranks != ranks)
    throw InputError(fmt::format("checkpoint '{}' was written on {}, this run has {}: restart it "
                                 "on {} ({}); a checkpoint is not reassembled over another rank "
                                 "count",
                                 where, rank_count(written_ranks), rank_count(ranks),
                                 rank_count(written_ranks),
                                 written_ranks == 1 ? "without mpirun, or mpirun -n 1"
                                                    : fmt::format("mpirun -n {}", written_ranks)));
  const nlohmann::json written_split = m.value("decomposition", nlohmann::json());
  if (written_split != decomposition)
    throw InputError(fmt::format("checkpoint '{}' splits the run as {}, this run splits it as {}: "
                                 "a restart needs the same decomposition",
                                 where, written_split.dump(), decomposition.dump()));
  c.file = checked_state_file(dir, file_entry(m, rank, where));
  c.build_difference = build_difference(m);
  c.archive = io::read_state_file(c.file);
  if (hex(c.archive.digest()) != file_entry(m, rank, where).value("data_checksum", ""))
    throw IOError(fmt::format("checkpoint file '{}' is damaged: its data do not match the "
                              "manifest's checksum",
                              c.file.string()));
  // A replicated solid: its entries from rank 0's file (checked as a whole above by its owner,
  // here by its size and checksum).
  const auto shared = m.value("solid", nlohmann::json::object())
                          .value("shared", nlohmann::json::object())
                          .value("entries", std::vector<std::string>{});
  if (rank != 0 && !shared.empty()) {
    const fs::path first = checked_state_file(dir, file_entry(m, 0, where));
    core::StateArchive from_first = io::read_state_file(first, shared);
    for (auto& [name, entry] : from_first.entries()) c.archive.put_entry(name, entry);
  }
  return c;
}

void check_solid_layout(const LoadedCheckpoint& c, const SolidLayout& model) {
  if (!c.manifest.contains("solid")) return;
  const nlohmann::json& block = c.manifest["solid"];
  const std::string kind = block.value("layout", ""), partition = block.value("partition", "");
  if (kind != model.kind || partition != model.partition)
    throw InputError(fmt::format("checkpoint '{}' holds the solid {}, this run steps it {}: a "
                                 "restart needs the solid laid out as when it was written",
                                 c.manifest_path.string(), layout_text(kind, partition),
                                 layout_text(model.kind, model.partition)));
}

} // namespace shockfrac::run
