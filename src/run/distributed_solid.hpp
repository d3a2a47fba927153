// A partitioned solid on the run's ranks (design.md 6): this rank's piece
// (solid/partitioned_solid.hpp) stepped with the halo-node and ghost exchanges between its
// halves, the whole body's diagnostics reduced every step, the elements eroded anywhere known
// on every rank, and rank 0 holding the whole body that the gathered state fills for outputs.
// Solid-only and coupled runs on several ranks share it.
#pragma once

#include "core/state_archive.hpp"
#include "par/communicator.hpp"
#include "run/solid_history.hpp"
#include "solid/partition_output.hpp"

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace shockfrac::run {

class DistributedSolid {
public:
  /// `whole`: the whole body built from the case on rank 0, null on the other ranks. Rank 0
  /// partitions it, sends every rank its piece's inputs (solid/piece_bytes.hpp) and keeps it for
  /// the outputs; the others never hold the whole body. `options`: the case's solid.
  /// `ghost_radius`: partitioned_solid_run.hpp's ghost_radius().
  DistributedSolid(std::unique_ptr<solid::SolidModel> whole, const solid::SolidOptions& options,
                   double ghost_radius, const par::Communicator& comm);
  ~DistributedSolid();

  const par::Communicator& comm() const { return comm_; }
  solid::PartitionedSolid& piece() { return *piece_; }
  const solid::PartitionedSolid& piece() const { return *piece_; }
  solid::PartitionMethod method() const { return method_; }
  /// Per node of the whole body: its owning rank.
  const std::vector<std::int32_t>& node_owner() const { return node_owner_; }

  /// One step of every piece (collective): nodes, halo nodes from their owners, elements, ghost
  /// states from theirs, the reductions. The report's `eroded` counts the whole body's.
  solid::StepReport step(double dt);
  /// Global ids of the elements the last step eroded, on every rank, ascending.
  const std::vector<std::uint32_t>& eroded_by_last_step() const { return eroded_last_; }

  std::size_t elements() const { return elements_; } // the whole body's
  std::size_t eroded() const { return eroded_; }     // the whole body's, so far
  /// The whole body's elements removed before the first step (a previous shot's, physics.md 6.4).
  std::size_t inherited() const { return inherited_; }
  double exchange_seconds() const { return exchange_seconds_; }

  /// The whole body's history row from the step's reductions and one sum of the kinetic energy
  /// and damage shares (collective; on every rank, without the gather).
  SolidHistoryRow history_row() const;
  /// Rank 0's whole body with the ranks' current state (gathered at most once per step:
  /// collective); null on the other ranks.
  const solid::SolidModel* gathered() const;
  /// The summary's solid.partition block: the method, rank 0's owned and ghost elements, and
  /// the elements and nodes each rank holds (collective).
  nlohmann::json partition_summary() const;
  /// Digest of the element owners: a restart must partition the body the same way.
  const std::string& partition_digest() const { return partition_digest_; }
  /// Checkpoint (physics.md 6.6): this rank's piece (ghosts included), the reduced diagnostics and
  /// the counters, under `prefix` (model_state.cpp).
  void save_state(core::StateArchive& archive, const std::string& prefix) const;
  void restore_state(const core::StateArchive& archive, const std::string& prefix);

private:
  void receive_piece(const solid::SolidOptions& options);
  void exchange_nodes();
  void exchange_elements();
  void reduce_step();

  const par::Communicator& comm_;
  std::unique_ptr<solid::SolidModel> whole_; // rank 0 only
  std::unique_ptr<solid::PartitionedSolid> piece_;
  solid::PartitionMethod method_{};
  std::vector<std::int32_t> node_owner_;
  solid::ReducedDiagnostics reduced_;
  std::size_t elements_ = 0, eroded_ = 0, inherited_ = 0;
  std::vector<std::uint32_t> eroded_last_;
  std::size_t events_seen_ = 0; // the piece's erosion events reduced so far
  double exchange_seconds_ = 0;
  mutable std::size_t gathered_steps_ = std::size_t(-1);
  std::string partition_digest_;
};

} // namespace shockfrac::run
