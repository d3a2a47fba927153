// The fluid grid of a distributed run cut into boxes (design.md 6): boxes per axis, each rank's
// box, and what `shockfrac check` prints of it.
#pragma once

#include "fluid/grid.hpp"
#include "io/case_options.hpp"

#include <array>
#include <string>

namespace shockfrac::run {

struct FluidPartition {
  std::array<int, 3> cells{1, 1, 1}; // global cells per axis
  std::array<int, 3> dims{1, 1, 1};  // boxes per axis
};

/// The split of the case's fluid grid over `ranks` ranks: the least halo area with every box at
/// least Grid::ghost_layers cells thick (InputError naming the rank count and the axis if none).
FluidPartition partition_fluid(const io::CaseOptions& options, int ranks);

/// The box of the rank at Cartesian `coords` (row-major rank order: z fastest, as MPI's).
fluid::GridBox box_of(const FluidPartition& partition, const std::array<int, 3>& coords);
std::array<int, 3> coords_of(const FluidPartition& partition, int rank);

/// What several ranks cannot run yet (InputError naming the option and the rank count): a case
/// without a fluid or a solid and solid-only loads on wetted faces. Checkpoints
/// and restarts run (one file per rank; run/checkpoints.hpp).
void refuse_on_several_ranks(const io::CaseOptions& options, int ranks);

/// `shockfrac check`'s lines: the boxes per axis, cells per rank (least, most) and the halo
/// cells a rank sends per exchange (most).
std::string partition_report(const io::CaseOptions& options, int ranks);

} // namespace shockfrac::run
