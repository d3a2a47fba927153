// The fluid side of the energy budget (physics.md 6.2), a diagnostic: the fluid's mass, energy
// and their outflow through the far-field sides. Total: E = rho e + rho |V|^2 / 2 with the flux
// (E + p) u_n, and the mass rho with rho u_n; the balance subtracts h0 times the mass balance
// (h0 = (E0 + p0) / rho0, the ambient enthalpy), an identity of the exact equations that removes
// the first-order terms (E0 and p0 times volumes and volume fluxes, of order J) which would
// otherwise drown W_in. Acoustic (second order): p'^2 / (2 rho0 c0^2) + rho |V|^2 / 2 with
// p' u_n, p' = p - p0; it misses what the scheme's dissipation turns into heat. Fluxes are
// estimated from the boundary cells' centre states, not the scheme's own.
#pragma once

#include "fluid/fluid_solver.hpp"

namespace shockfrac::diagnostics {

struct FluidEnergy {
  double total = 0.0;    // J, full domain, over the active cells
  double acoustic = 0.0; // J
  double mass = 0.0;     // kg
};

/// The ambient specific enthalpy h0 = (E0 + p0) / rho0 (J/kg) of the balance's total form.
double ambient_enthalpy(const fluid::FluidSolver& solver);

/// Energies and mass of the active cells (J, full domain); on a distributed run's box, the box's
/// share (summed over the ranks by the caller), as is the outflow.
FluidEnergy fluid_energy(const fluid::FluidSolver& solver);
/// Outflow rates through the far-field and outflow sides (W, full domain; inflow negative).
FluidEnergy far_field_outflow(const fluid::FluidSolver& solver);

} // namespace shockfrac::diagnostics
