// The ambient water a wave runs through (physics.md 1.1, 2.2): its stiffened gas and its
// resting state, with the sound speed c0 and impedance rho0 c0 of that state.
#pragma once

#include "core/stiffened_gas.hpp"

namespace shockfrac::waveform {

struct Water {
  StiffenedGas eos{};
  double rho0 = 1000.0; // kg/m^3
  double p0 = 1e5;      // Pa
  /// c0 = sqrt(gamma (p0 + p_inf) / rho0), m/s.
  double c0() const { return eos.sound_speed(rho0, p0); }
  /// rho0 c0, kg/(m^2 s).
  double impedance() const { return rho0 * c0(); }
};

} // namespace shockfrac::waveform
