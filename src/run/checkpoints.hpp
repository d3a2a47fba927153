// Checkpoints of a run (physics.md 6.6, design.md 6): when to write one (simulated time, wall
// time, a signal), its files (checkpoint/checkpoint_NNNN.rankRRRR.h5, one per rank with what that
// rank steps: its fluid box, and the solid it steps unless rank 0's file holds the replicated
// solid for every rank; the manifest checkpoint_NNNN.json that rank 0 writes once every rank's
// file is complete), and the latest one found and checked on restart.
#pragma once

#include "core/state_archive.hpp"
#include "io/case_options.hpp"
#include "run/solid_layout.hpp"

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace shockfrac::run {

inline constexpr int checkpoint_format_version = 2; // 2: one internal-force buffer

/// FNV-1a hash of the resolved case without time.end and output (what a restart may change).
std::string checkpoint_case_hash(const io::CaseOptions& options);

class Checkpoints {
public:
  /// `next_index`: the number of the next checkpoint (after a restart: the loaded one + 1).
  /// `decomposition`: how the run is split over its ranks (the manifest records it; null on one).
  Checkpoints(const io::CheckpointOptions& options, std::filesystem::path run_dir,
              std::string case_hash, int next_index,
              nlohmann::json decomposition = nlohmann::json());

  /// Whether output.checkpoint asks for one at simulated time t (every) or now (wall). On
  /// several ranks the caller agrees on it (the wall clocks differ).
  bool due(double t) const;
  /// Writes the next checkpoint at simulated time t (step `step` of shot `shot`); collective on
  /// several ranks: each rank's state file (without the entries `solid.shared` on ranks other
  /// than 0), then rank 0's manifest with `solid` in its "solid" block; removes all but the last
  /// two. Returns the manifest's path and the bytes of every rank's archive.
  struct Written {
    std::filesystem::path manifest;
    double bytes = 0;
  };
  Written write(core::StateArchive archive, double t, long step, int shot,
                const SolidLayout& solid = {});
  /// The periodic checkpoints continue after simulated time t (a restart).
  void resume_after(double t);

private:
  io::CheckpointOptions options_;
  std::filesystem::path dir_; // run_dir/checkpoint
  std::string case_hash_;
  nlohmann::json decomposition_;
  int next_index_ = 0;
  double next_time_ = 0.0;
  std::chrono::steady_clock::time_point last_write_;
};

struct LoadedCheckpoint {
  core::StateArchive archive;
  nlohmann::json manifest;
  std::filesystem::path manifest_path, file; // file: this rank's
  int index = 0;
  std::string build_difference; // empty when this build wrote it (see build_difference)
};

/// Empty when `manifest` was written by this build (commit, tree, compiler, flags, SIMD target);
/// else what differs. A restart across builds continues, but need not be bit for bit.
std::string build_difference(const nlohmann::json& manifest);

/// The latest complete checkpoint of `run_dir`, checked against the case, the thread count, the
/// rank count and the decomposition (`decomposition` as given to Checkpoints), with this rank's
/// file read (and the shared entries of a replicated solid from rank 0's): InputError for none or
/// a foreign one (format version, case hash, threads, ranks; a checkpoint is not reassembled over
/// another rank count), IOError for a truncated or damaged one; every message names the file.
LoadedCheckpoint load_latest_checkpoint(const std::filesystem::path& run_dir,
                                        const std::string& case_hash, int threads, int ranks = 1,
                                        int rank = 0,
                                        const nlohmann::json& decomposition = nlohmann::json());

/// InputError naming both when `checkpoint` holds the solid otherwise than `model` steps it
/// (replicated against partitioned, another partition); a manifest without a "solid" block (an
/// older one) is not checked.
void check_solid_layout(const LoadedCheckpoint& checkpoint, const SolidLayout& model);

} // namespace shockfrac::run
