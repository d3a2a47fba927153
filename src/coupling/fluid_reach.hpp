// Which fluid cells the grid can actually fill from the far field (physics.md 1.4, 3.2): a crack
// or void that does not connect to the exterior water stays inactive. On the fluid grid that
// means the cells of gaps narrower than it can carry flow through, and every pocket no path of
// fluid cells joins to a far-field side.
#pragma once

#include "coupling/intersector.hpp"

#include <cstdint>
#include <vector>

namespace shockfrac::coupling {

/// Deactivates, in `active` (storage-indexed like the lattice), (1) the fluid cells that lie in
/// no block of min_gap^d fluid cells (a morphological opening; min_gap <= 1: none; beyond a
/// far-field side the blocks see water, beyond the axis or a symmetry plane the mirror image),
/// then (2) the fluid cells that no face-connected path of fluid cells joins to a far-field side:
/// the lattice's sides except the axis (the lower y bound in axisymmetry) and the declared 3D
/// symmetry planes (Lattice::symmetry). Returns the number of cells
/// deactivated. Works on the box of the inactive cells (plus one cell); nothing to do without
/// any. Without any fluid cell on the box's faces that are far field or inside the lattice, (2)
/// is skipped.
std::size_t close_unreachable_fluid(const Lattice& lattice, int min_gap,
                                    std::vector<std::uint8_t>& active);

} // namespace shockfrac::coupling
