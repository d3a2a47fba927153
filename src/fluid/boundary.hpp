// Boundary conditions as ghost-cell primitive states (physics.md 3.1): slip wall / symmetry
// (mirror, normal velocity reversed), zero-gradient outflow, and a non-reflecting characteristic
// far field (outgoing acoustic invariant p + Z u_n from inside, incoming p - Z u_n from ambient).
#pragma once

#include "fluid/fields.hpp"
#include "fluid/fluid_options.hpp"
#include "fluid/grid.hpp"
#include "fluid/stiffened_gas.hpp"

#include <array>

namespace shockfrac::fluid {

using SideConditions = std::array<SideCondition, 6>;  // x-, x+, y-, y+, z-, z+

/// Symmetry on the axis (axisymmetric r-) and on the 3D cut planes (y-, z-), the far field
/// elsewhere, then the per-side overrides of `options.sides`.
SideConditions resolve_sides(Geometry geometry, const BoundaryOptions& options);

/// Fills the ghost layers of the primitive fields `w` (rho, u, v, w, p) from the interior.
void fill_ghosts(const Grid& grid, const SideConditions& sides, const Primitive& ambient,
                 const StiffenedGas& eos, Fields& w);

} // namespace shockfrac::fluid
