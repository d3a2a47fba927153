// Eq. 20 by adaptive Gauss-Kronrod quadrature split at the waveform's breakpoints.
#include "waveform/acoustic_energy.hpp"

#include "core/error.hpp"
#include "waveform/numerics.hpp"
#include "waveform/radial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace shockfrac::waveform {

double weighted_area(double diameter, RadialProfile profile) {
  if (!(diameter > 0.0) || !std::isfinite(diameter))
    throw InputError(fmt::format("diameter: expected a positive length, got {}", diameter));
  const double R = 0.5 * diameter;
  const double pi = std::numbers::pi;
  if (profile == RadialProfile::none) return pi * R * R;
  // g is a quartic up to the hold radius and constant beyond.
  const double r1 = std::min(R, lithotripter_hold_radius);
  const double inner = integrate(
      [&](double r) {
        const double g = radial_amplitude(profile, r);
        return 2.0 * pi * r * g * g;
      },
      0.0, r1, 1e-13);
  const double g1 = radial_amplitude(profile, lithotripter_hold_radius);
  return inner + (R > r1 ? pi * (R * R - r1 * r1) * g1 * g1 : 0.0);
}

double pressure_squared_integral(const Waveform& w, Phase phase) {
  return integrate_piecewise(
      [&](double t) {
        const double p = w.pressure(t);
        if (phase == Phase::tensile && p > 0.0) return 0.0;
        if (phase == Phase::compressive && p < 0.0) return 0.0;
        return p * p;
      },
      w.breakpoints(), 1e-11);
}

AcousticEnergy acoustic_energy(const Waveform& w, double diameter, RadialProfile profile,
                               const Water& water) {
  AcousticEnergy e;
  e.area = weighted_area(diameter, RadialProfile::none);
  e.weighted_area = weighted_area(diameter, profile);
  const double z = water.impedance();
  e.E_p = e.weighted_area * pressure_squared_integral(w, Phase::all) / z;
  e.E_p_tensile = e.weighted_area * pressure_squared_integral(w, Phase::tensile) / z;
  return e;
}

} // namespace shockfrac::waveform
