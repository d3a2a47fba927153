// Exact Riemann solver for the stiffened gas (physics.md 3.1; Toro ch. 4 with p -> p + p_inf):
// Newton iteration on the star pressure, sampling of the self-similar solution at xi = x/t.
#pragma once

#include "fluid/stiffened_gas.hpp"

namespace shockfrac::fluid {

/// The star region of a Riemann problem; left and right may have different EOS.
struct RiemannSolution {
  State1D left{}, right{};
  StiffenedGas eos_left{}, eos_right{};
  double p_star = 0.0;         // Pa
  double u_star = 0.0;         // m/s
  double rho_star_left = 0.0;  // kg/m3
  double rho_star_right = 0.0; // kg/m3
  bool left_shock = false;     // the left wave is a shock (else a rarefaction)
  bool right_shock = false;
  int iterations = 0;
};

/// Solves the Riemann problem. Throws NumericalError on vacuum (cavitation) or inadmissible
/// data, naming the states.
RiemannSolution solve_riemann(const State1D& left, const State1D& right,
                              const StiffenedGas& eos_left, const StiffenedGas& eos_right);

inline RiemannSolution solve_riemann(const State1D& left, const State1D& right,
                                     const StiffenedGas& eos) {
  return solve_riemann(left, right, eos, eos);
}

/// The solution at xi = x/t (m/s) and which side of the contact it lies on (for the EOS).
struct SampledState {
  State1D state{};
  bool left_of_contact = true;
};
SampledState sample(const RiemannSolution& s, double xi);

/// Speeds of the left and right waves: shock speed, or rarefaction head (outer) and tail (inner).
struct WaveSpeeds {
  double left_head = 0.0, left_tail = 0.0, right_head = 0.0, right_tail = 0.0;
};
WaveSpeeds wave_speeds(const RiemannSolution& s);

} // namespace shockfrac::fluid
