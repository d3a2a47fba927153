// Boundary conditions as ghost-cell primitive states (physics.md 3.1): slip wall / symmetry
// (mirror, normal velocity reversed), zero-gradient outflow, and a non-reflecting characteristic
// far field (outgoing Riemann invariant u_n + 2c/(gamma-1) from inside, incoming from the exterior
// state: the ambient at rest, or the incident wave's free field where one is given).
#pragma once

#include "fluid/fields.hpp"
#include "fluid/fluid_options.hpp"
#include "fluid/grid.hpp"
#include "fluid/halo_exchange.hpp"
#include "fluid/stiffened_gas.hpp"

#include <array>
#include <functional>
#include <vector>

namespace shockfrac::fluid {

using SideConditions = std::array<SideCondition, 6>; // x-, x+, y-, y+, z-, z+

/// Symmetry on the axis (axisymmetric r-) and on the declared 3D symmetry planes (y-, z-), the
/// far field elsewhere, then the per-side overrides of `options.sides`.
SideConditions resolve_sides(Geometry geometry, const BoundaryOptions& options,
                             SymmetryPlanes symmetry = {});

/// The exterior state of the non-reflecting far field at a boundary position (m).
using FarFieldState = std::function<Primitive(const std::array<double, 3>&)>;

/// The exterior states of the far field's boundary cells, kept from the fill that evaluated them
/// while `filled` (the same exterior: e.g. RK4's two stages at each stage time).
struct FarFieldStates {
  std::vector<Primitive> states;
  bool filled = false;
};

/// Fills the ghost layers of the primitive fields `w` (rho, u, v, w, p) from the interior. The
/// far field's exterior is `exterior` at the boundary cell's centre if given, else the ambient;
/// with `kept`, evaluated only when it is not yet filled, and kept there.
/// Sides `shared` with a neighbouring box are left to the halo exchange.
void fill_ghosts(const Grid& grid, const SideConditions& sides, const Primitive& ambient,
                 const StiffenedGas& eos, Fields& w, const FarFieldState& exterior = {},
                 const SharedSides& shared = {}, FarFieldStates* kept = nullptr);

} // namespace shockfrac::fluid
