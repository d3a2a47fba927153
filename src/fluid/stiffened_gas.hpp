// The fluid's states over the stiffened gas of core/ (physics.md 1.1): primitive and conserved
// states, their conversions and the Euler flux. Pointwise, SI units.
#pragma once

#include "core/stiffened_gas.hpp"

namespace shockfrac::fluid {

using shockfrac::State1D;
using shockfrac::StiffenedGas;

/// Primitive state: density (kg/m3), velocity (m/s; x, y/r, z), pressure (Pa, absolute).
struct Primitive {
  double rho = 0.0;
  double u = 0.0;
  double v = 0.0;
  double w = 0.0;
  double p = 0.0;
};

/// Conserved state per volume: rho, momentum rho V, total energy rho E (J/m3).
/// Also used for fluxes (per area and time) and residuals (per volume and time).
struct Conserved {
  double rho = 0.0;
  double mx = 0.0;
  double my = 0.0;
  double mz = 0.0;
  double E = 0.0;
};

inline Conserved to_conserved(const Primitive& q, const StiffenedGas& eos) {
  const double kinetic = 0.5 * q.rho * (q.u * q.u + q.v * q.v + q.w * q.w);
  return {q.rho, q.rho * q.u, q.rho * q.v, q.rho * q.w, eos.internal_energy(q.p) + kinetic};
}

inline Primitive to_primitive(const Conserved& c, const StiffenedGas& eos) {
  const double inv = 1.0 / c.rho;
  const double u = c.mx * inv, v = c.my * inv, w = c.mz * inv;
  const double kinetic = 0.5 * (c.mx * u + c.my * v + c.mz * w);
  return {c.rho, u, v, w, eos.pressure(c.E - kinetic)};
}

/// Euler flux along +x of a primitive state (the face frame: u normal, v and w tangential).
inline Conserved physical_flux(const Primitive& q, const StiffenedGas& eos) {
  const Conserved c = to_conserved(q, eos);
  return {c.mx, c.mx * q.u + q.p, c.my * q.u, c.mz * q.u, (c.E + q.p) * q.u};
}

} // namespace shockfrac::fluid
