// partition_fluid: par's box decomposition applied to the case's fluid grid.
#include "run/fluid_partition.hpp"

#include "core/error.hpp"
#include "par/box_decomposition.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::run {

FluidPartition partition_fluid(const io::CaseOptions& options, int ranks) {
  const fluid::Grid grid(options.fluid.geometry, options.fluid.grid);
  FluidPartition p;
  p.cells = grid.cells_per_axis();
  p.dims = par::choose_box_dims(p.cells, grid.dimensions(), ranks, fluid::Grid::ghost_layers);
  return p;
}

std::array<int, 3> coords_of(const FluidPartition& p, int rank) {
  return {rank / (p.dims[1] * p.dims[2]), (rank / p.dims[2]) % p.dims[1], rank % p.dims[2]};
}

fluid::GridBox box_of(const FluidPartition& p, const std::array<int, 3>& coords) {
  fluid::GridBox box;
  for (std::size_t a = 0; a < 3; ++a) {
    const auto range = par::box_range(p.cells[a], p.dims[a], coords[a]);
    box.lo[a] = range[0];
    box.hi[a] = range[1];
  }
  return box;
}

void refuse_on_several_ranks(const io::CaseOptions& options, int ranks) {
  const auto refuse = [&](const std::string& what) {
    throw InputError(fmt::format("{} ranks: {} is not yet supported on more than one rank (run it "
                                 "on one rank: without mpirun, or mpirun -n 1)",
                                 ranks, what));
  };
  // design.md 6: coupled cases run with the fluid cut into boxes and the whole solid on every
  // rank; solid-only cases with the solid partitioned (solid/partition.hpp).
  if (!options.has_fluid && !options.solid) refuse("a case without a fluid");
  if (options.solid && !options.has_fluid && options.load.faces == "wetted")
    refuse("solid.load.faces = wetted (faces opened by erosion are not yet found across ranks)");
}

std::string partition_report(const io::CaseOptions& options, int ranks) {
  const FluidPartition p = partition_fluid(options, ranks);
  long least = std::numeric_limits<long>::max(), most = 0, halo = 0;
  for (int r = 0; r < ranks; ++r) {
    const auto coords = coords_of(p, r);
    const fluid::GridBox b = box_of(p, coords);
    std::array<long, 3> n{};
    for (std::size_t a = 0; a < 3; ++a) n[a] = b.hi[a] - b.lo[a];
    const long cells = n[0] * n[1] * n[2];
    least = std::min(least, cells);
    most = std::max(most, cells);
    long sent = 0;
    for (std::size_t a = 0; a < 3; ++a) {
      const int sides = (coords[a] > 0) + (coords[a] + 1 < p.dims[a]);
      sent += sides * fluid::Grid::ghost_layers * n[(a + 1) % 3] * n[(a + 2) % 3];
    }
    halo = std::max(halo, sent);
  }
  return fmt::format("decomposition: {} rank{}, fluid boxes {} x {} x {} of a {} x {} x {} grid; "
                     "cells per rank {} to {}; halo: at most {} cells ({:.2f} MB) sent per "
                     "rank and stage\n",
                     ranks, ranks > 1 ? "s" : "", p.dims[0], p.dims[1], p.dims[2], p.cells[0],
                     p.cells[1], p.cells[2], least, most, halo, halo * 5 * 8 / 1048576.0);
}

} // namespace shockfrac::run
