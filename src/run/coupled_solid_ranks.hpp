// The partitioned solid of a coupled run on several ranks (coupling/solid_ranks.hpp over
// distributed_solid.hpp): every rank keeps the whole body's mesh and which elements are eroded
// (erosion events are exchanged every step), rebuilds the whole wetted surface from them as one
// rank would, gives its piece the faces that bound its elements, and gathers the surface nodes'
// positions and velocities from their owners in one collective per interface update.
#pragma once

#include "coupling/solid_ranks.hpp"
#include "io/case_options.hpp"
#include "run/distributed_solid.hpp"

namespace shockfrac::run {

class CoupledSolidRanks final : public coupling::SolidRanks {
public:
  /// `whole_mesh`: the mesh of the body `solid` was made from; `removed`: per element of it, those
  /// a previous shot removed (physics.md 6.4; empty: none).
  CoupledSolidRanks(DistributedSolid& solid, solid::Mesh whole_mesh,
                    std::vector<std::uint8_t> removed = {});

  solid::StepReport step(double dt) override;
  const coupling::Surface& surface_at(std::span<const double> u,
                                      std::span<const double> v) override;

  const solid::Mesh& whole_mesh() const { return mesh_; }
  /// Seconds in the surface gathers and the bytes this rank sent in them.
  double gather_seconds() const { return seconds_; }
  double bytes_sent() const { return bytes_; }
  /// Checkpoint: the whole body's eroded flags under `name`; restoring rebuilds the surface
  /// (after the piece itself is restored).
  void save_state(core::StateArchive& archive, const std::string& name) const;
  void restore_state(const core::StateArchive& archive, const std::string& name);

private:
  void rebuild_surface(); // from eroded_: the whole surface, the piece's faces, who sends what

  DistributedSolid& solid_;
  solid::Mesh mesh_;
  std::vector<std::uint8_t> eroded_; // per element of the whole body
  coupling::SolidSurface surface_;
  std::vector<std::uint32_t> own_nodes_; // the piece's local nodes this rank sends, in order
  std::vector<std::uint32_t> received_;  // surface node of each gathered node, in rank order
  double seconds_ = 0, bytes_ = 0;
};

/// The solid of a coupled run: the whole body on this rank (one rank, or replicated on every
/// rank), or partitioned (distributed and ranks set).
struct CoupledSolid {
  std::unique_ptr<solid::SolidModel> whole;
  std::unique_ptr<DistributedSolid> distributed;
  std::unique_ptr<CoupledSolidRanks> ranks;

  /// The model the integrator steps: the whole body, or this rank's piece.
  solid::SolidModel& stepped();
  const solid::SolidModel& stepped() const;
  /// The whole body at the current state: this rank's, or (partitioned) rank 0's gathered copy
  /// and null elsewhere; collective when partitioned.
  const solid::SolidModel* current() const;
  /// The whole body's history row on every rank (partitioned: reduced, without a gather).
  SolidHistoryRow history_row() const;
  const solid::Mesh& whole_mesh() const;
};

/// `partitioned`: on the world communicator's ranks (several); else the whole body here. Either
/// with the damage `carried` from the previous shot (physics.md 6.4) when given (partitioned:
/// rank 0's, null on the other ranks).
CoupledSolid make_coupled_solid(const io::CaseOptions& options, const solid::DamageHistory* carried,
                                bool partitioned);

} // namespace shockfrac::run
