// The outputs of a partitioned solid: each rank packs its owned state; rank 0 writes the pieces
// and the reduced diagnostics into a model of the whole body, whose serial output code (fields,
// history, probes, summary) then reads the run as one.
#pragma once

#include "solid/partitioned_solid.hpp"

#include <optional>
#include <span>
#include <vector>

namespace shockfrac::solid {

/// What the ranks reduced over the run (partitioned runs): the summed shares of the last step,
/// the running maxima of the ledger, and the peaks and critical zone with global element ids.
struct ReducedDiagnostics {
  std::array<double, PartitionShares::count> sums{};
  double work_max = 0.0, residual_max = 0.0;
  PeakStress current{}, peak{};
  std::optional<PeakStress> peak_before_fracture;
  std::optional<CriticalZone> critical_zone;
};

/// Owned nodes (u, v, f_int, f_ext, mass, 1/mass, intact count), owned elements (state,
/// stiffness factor) and owned erosion events, by global id.
std::vector<double> pack_owned_state(const PartitionedSolid& piece);

/// `global` (built from the same options, never stepped) takes the ranks' packed pieces
/// (concatenated in any order), the reduced diagnostics, and the clock and load of `piece`.
void assign_gathered_state(SolidModel& global, std::span<const double> pieces,
                           const ReducedDiagnostics& reduced, const PartitionedSolid& piece);

} // namespace shockfrac::solid
