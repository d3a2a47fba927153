// Incident-shock initial state (physics.md 2.2).
#include "waveform/incident_shock.hpp"

#include "core/error.hpp"
#include "waveform/radial_profile.hpp"

#include <cmath>
#include <fmt/format.h>

namespace shockfrac::waveform {

double ambient_sound_speed(const IncidentShock& shock) {
  return shock.water.c0();
}

double pulse_tail(const IncidentShock& shock) {
  return shock.front - ambient_sound_speed(shock) * shock.waveform.duration();
}

State1D incident_state(const IncidentShock& shock, double x, double r) {
  const Water& water = shock.water;
  const double c0 = ambient_sound_speed(shock);
  if (x > shock.front || x < pulse_tail(shock)) return {water.rho0, 0.0, water.p0};
  const double p = water.p0 + radial_amplitude(shock.radial, r) *
                                  shock.waveform.pressure((shock.front - x) / c0);
  const double pbar = p + water.eos.p_inf;
  if (!(pbar > 0.0))
    throw NumericalError(fmt::format(
        "incident shock: p + p_inf = {} Pa <= 0 at x = {} m, r = {} m (tension beyond the EOS)",
        pbar, x, r));
  const double rho =
      water.rho0 * std::pow(pbar / (water.p0 + water.eos.p_inf), 1.0 / water.eos.gamma);
  if (shock.velocity == IncidentVelocity::linear)
    return {rho, (p - water.p0) / (water.rho0 * c0), p};
  const double c = std::sqrt(water.eos.gamma * pbar / rho);
  return {rho, 2.0 * (c - c0) / (water.eos.gamma - 1.0), p};
}

State1D incident_state(const IncidentShock& shock, double x, double r, double t) {
  const double c0 = ambient_sound_speed(shock);
  // Characteristic speed u + c of the initial state at x0.
  auto speed = [&](double x0) {
    const State1D s = incident_state(shock, x0, r);
    return s.u + shock.water.eos.sound_speed(s.rho, s.p);
  };
  double x0 = x - c0 * t; // exact ahead of the front and behind the tail (ambient there)
  if (t <= 0.0) return incident_state(shock, x, r);
  // Fixed point x0 = x - (u + c)(x0) t: a contraction while |d(u + c)/dx0| t < 1.
  for (int it = 0; it < 50; ++it) {
    const double next = x - speed(x0) * t;
    const bool done = std::abs(next - x0) < 1e-12 * (1.0 + std::abs(x));
    x0 = next;
    if (done) break;
  }
  return incident_state(shock, x0, r);
}

} // namespace shockfrac::waveform
