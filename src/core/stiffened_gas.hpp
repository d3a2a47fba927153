// The water of every module (physics.md 1.1): the stiffened-gas equation of state
// p = (gamma - 1) rho e - gamma p_inf, c^2 = gamma (p + p_inf) / rho, and a one-dimensional
// primitive state. The water defaults (6.12, 343 MPa) live here and only here. Pointwise, SI.
#pragma once

#include <cmath>

namespace shockfrac {

/// Stiffened gas: gamma (dimensionless) and p_inf (Pa). Water: 6.12, 343 MPa.
struct StiffenedGas {
  double gamma = 6.12;
  double p_inf = 343e6;

  /// Sound speed (m/s) of density rho (kg/m3) and pressure p (Pa).
  double sound_speed(double rho, double p) const { return std::sqrt(gamma * (p + p_inf) / rho); }
  /// Internal energy per volume rho e (J/m3).
  double internal_energy(double p) const { return (p + gamma * p_inf) / (gamma - 1.0); }
  /// Pressure (Pa) from internal energy per volume rho e (J/m3).
  double pressure(double rho_e) const { return (gamma - 1.0) * rho_e - gamma * p_inf; }
  /// Admissible state: finite, rho > 0 and p + p_inf > 0.
  bool admissible(double rho, double p) const {
    return std::isfinite(rho) && std::isfinite(p) && rho > 0.0 && p + p_inf > 0.0;
  }
};

/// One-dimensional primitive state (a face-normal frame, or along x): density, velocity,
/// pressure.
struct State1D {
  double rho = 0.0; // kg/m3
  double u = 0.0;   // m/s
  double p = 0.0;   // Pa
};

} // namespace shockfrac
