// A rank's piece of a partitioned solid (design.md 6): the serial SolidModel on its LocalPart
// (owned elements and ghosts), stepped in two halves. Between them the caller overwrites the
// halo nodes (u, v) from their owners; after the second it overwrites the ghosts' states (D,
// release, nonlocal sigma_bar) from theirs. The ghosts are computed here too, from the same
// inputs as on their owners, so that an owned node's force and mass are summed over all its
// elements in global element order: the serial bits on any rank count. Energy sums count the
// owned elements and nodes only; diagnostics add the ranks' shares (partition_output.hpp).
#pragma once

#include "solid/local_part.hpp"
#include "solid/solid_model.hpp"

#include <array>
#include <span>
#include <vector>

namespace shockfrac::solid {

/// This rank's shares of the solid's global diagnostics after a step.
struct PartitionShares {
  // Summed over ranks: the energy ledger (physics.md 6.2, modelled part) at the budget level,
  // the strain energy at time(), and the owned elements eroded by the step.
  enum Sum : std::size_t { // sums[]: the ledger's parts, then the strain now and the erosions
    work,
    work_ahead,
    kinetic,
    strain,
    damage,
    eroded,
    viscous,
    damage_new,
    eroded_new,
    viscous_new,
    initial,
    strain_now,
    eroded_step,
    count
  };
  std::array<double, count> sums{};
  // The largest sigma_1 of the local elements now and the lowest global element holding it.
  double sigma1_max = 0.0;
  std::uint32_t sigma1_element = 0;
};

/// What a rank needs to build its piece without the whole body (rank 0 sends it,
/// piece_bytes.hpp): its part, the whole body's stable step, bulk-viscosity bound and nonlocal
/// window, its elements' strengths (empty without a statistical specimen) and the damage they
/// inherit from the previous shot of a sequence (physics.md 6.4; empty in a first shot).
struct PieceInputs {
  LocalPart part;
  double critical_dt = 0.0, h_min = 0.0, viscous_xi = 0.0, strength_min = 0.0;
  int window_length = 1;
  std::vector<double> strength;
  DamageHistory inherited;
};

/// Rank `rank`'s inputs from the whole body's model, freshly built from the options (and given
/// the previous shot's damage, if any: SolidModel::inherit_damage).
/// `index`: index_parts of the global mesh under p (rank 0 makes every piece from one).
PieceInputs piece_inputs(const SolidModel& global, const ElementPartition& p, int rank,
                         const PartIndex& index);
PieceInputs piece_inputs(const SolidModel& global, const ElementPartition& p, int rank);

class PartitionedSolid {
public:
  /// `global`: the whole body's model, freshly built from the options (the mesh, the stable step,
  /// the strengths and the nonlocal window are taken from it).
  PartitionedSolid(const SolidModel& global, const ElementPartition& p, int rank);
  /// From the inputs rank 0 made (piece_inputs) and the case's options.
  PartitionedSolid(PieceInputs inputs, const SolidOptions& options);

  const LocalPart& part() const { return part_; }
  const SolidModel& model() const { return model_; }
  SolidModel& model() { return model_; }

  /// physics.md 3.4 in two halves: the nodal update (InputError for dt beyond the stable step),
  /// then the element pass, damage, erosion (the report counts the local elements, ghosts too).
  void advance_nodes(double dt);
  StepReport advance_elements(double dt);

  /// u and v (components() each) of the given local nodes, and back.
  std::vector<double> pack_nodes(std::span<const std::uint32_t> nodes) const;
  void unpack_nodes(std::span<const std::uint32_t> nodes, std::span<const double> values);
  /// The evolving state of the given local elements, and back. NumericalError if a ghost's
  /// erosion disagrees with its owner's (the partition would no longer be the serial run).
  std::vector<double> pack_elements(std::span<const std::uint32_t> elements) const;
  void unpack_elements(std::span<const std::uint32_t> elements, std::span<const double> values);

  /// Coupled runs (design.md 6): the piece's wetted faces become those of `whole` (the whole
  /// body's wetted surface, global element ids, in the serial order) that bound its elements,
  /// so that faces opened by erosion elsewhere are found as on one rank. Pressures of surviving
  /// faces are kept.
  void assign_wetted_surface(std::span<const SurfaceFace> whole);

  PartitionShares shares() const;
  /// The owned elements' share of the first crack's critical zone (near_critical_zone).
  CriticalZone critical_zone_share() const;
  /// The owned share of the history's sums: the kinetic energy at time() (kinetic_energy()
  /// without the body factor), the volume times D and the volume of the owned elements.
  std::array<double, 3> history_shares() const;

private:
  LocalPart part_;
  SolidModel model_;
  std::vector<std::uint32_t> owned_dofs_;
  std::vector<double> force_; // F = f_ext - f_int of the owned dofs before the nodal update
  std::size_t events_before_ = 0, eroded_step_ = 0;
};

} // namespace shockfrac::solid
