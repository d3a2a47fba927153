// One-sided (wall) Riemann problem of physics.md 3.2: fluid on the left of a wall moving with
// normal velocity u_w; closed-form reflected shock or rarefaction, optionally held at the
// cavitation floor p_min (physics.md 6.3). Pointwise, SI units.
#pragma once

#include "fluid/stiffened_gas.hpp"

namespace shockfrac::fluid {

/// The state at the wall: pressure and density behind the reflected wave (velocity = u_w).
struct WallStar {
  double p = 0.0;          // Pa
  double rho = 0.0;        // kg/m3
  double wave_speed = 0.0; // m/s: reflected shock speed, or the rarefaction's head speed
  bool shock = false;      // compression (u > u_w): shock; else rarefaction
  // The cavitation cut-off (physics.md 6.3) acted: p* held at p_min, or (the coupling's
  // interface flux) a second-order face state below p_min replaced by the star state.
  bool floored = false;
};

/// `state.u` is the fluid velocity along the normal pointing from the fluid into the wall,
/// `u_w` the wall's velocity along the same normal. Throws NumericalError on vacuum.
WallStar wall_riemann(const State1D& state, double u_w, const StiffenedGas& eos);

/// The same with the cavitation cut-off (physics.md 6.3): p* is held at >= p_min (Pa), rho* then
/// on the isentrope through `state` at p_min; vacuum gives p* = p_min. p_min = -infinity is
/// the form above.
WallStar wall_riemann(const State1D& state, double u_w, const StiffenedGas& eos, double p_min);

} // namespace shockfrac::fluid
