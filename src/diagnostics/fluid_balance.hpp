// The fluid side of the energy budget (physics.md 6.2), a diagnostic: the fluid's energy and its
// outflow through the far-field sides, in two forms. Total: E = rho e + rho |V|^2 / 2 with the
// flux (E + p) u_n. Acoustic (second order): p'^2 / (2 rho0 c0^2) + rho |V|^2 / 2 with p' u_n,
// p' = p - p0. Fluxes are estimated from the boundary cells' centre states, not the scheme's own.
// The total form does not close to W_in: on fixed cells it carries first-order terms (the wall
// moving through cells, enthalpy rho0 h0 times volume fluxes) of order J, far above W_in, that
// cancel only with the scheme's exact fluxes. The acoustic form misses the scheme's dissipation.
#pragma once

#include "fluid/fluid_solver.hpp"

namespace shockfrac::diagnostics {

struct FluidEnergy {
  double total = 0.0;    // J, full domain, over the active cells
  double acoustic = 0.0; // J
};

/// Energies of the active cells (J, full domain); on a distributed run's box, the box's share
/// (summed over the ranks by the caller), as is the outflow.
FluidEnergy fluid_energy(const fluid::FluidSolver& solver);
/// Outflow rates through the far-field and outflow sides (W, full domain; inflow negative).
FluidEnergy far_field_outflow(const fluid::FluidSolver& solver);

} // namespace shockfrac::diagnostics
