// Effective acoustic energy of the incident wave, Eq. 20 (physics.md 2.4):
//   E_p = 1/(rho0 c0) * integral_A g(r)^2 dA * integral_0^T p(t)^2 dt   over a disc of diameter d,
// and the same integral restricted to the tensile phase (p < 0).
#pragma once

#include "waveform/water.hpp"
#include "waveform/waveform.hpp"

namespace shockfrac::waveform {

/// integral of g(r)^2 over a disc of diameter d (m): pi d^2 / 4 without a profile. m^2.
double weighted_area(double diameter, RadialProfile profile);

enum class Phase { all, tensile, compressive };

/// integral_0^T p^2 dt over the whole waveform, or where p < 0 (tensile) or p > 0. Pa^2 s.
double pressure_squared_integral(const Waveform& w, Phase phase = Phase::all);

struct AcousticEnergy {
  double E_p = 0.0;           // J
  double E_p_tensile = 0.0;   // J, tensile phase alone
  double area = 0.0;          // m^2, pi d^2 / 4
  double weighted_area = 0.0; // m^2, integral of g^2 dA (= area without a profile)
};

/// Eq. 20 over a disc of diameter d (m), weighted by g(r)^2 when a profile is given.
AcousticEnergy acoustic_energy(const Waveform& w, double diameter,
                               RadialProfile profile = RadialProfile::none,
                               const Water& water = {});

} // namespace shockfrac::waveform
