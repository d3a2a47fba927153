// Incident-shock initial state (physics.md 2.2).
#include "waveform/incident_shock.hpp"

#include "core/error.hpp"
#include "waveform/radial_profile.hpp"

#include <cmath>
#include <fmt/format.h>

namespace shockfrac::waveform {

double ambient_sound_speed(const IncidentShock& shock) {
  return std::sqrt(shock.gamma * (shock.p0 + shock.p_inf) / shock.rho0);
}

double pulse_tail(const IncidentShock& shock) {
  return shock.front - ambient_sound_speed(shock) * shock.waveform.duration();
}

PrimitiveState incident_state(const IncidentShock& shock, double x, double r) {
  const double c0 = ambient_sound_speed(shock);
  if (x > shock.front || x < pulse_tail(shock)) return {shock.rho0, 0.0, shock.p0};
  const double p = shock.p0 + radial_amplitude(shock.radial, r) *
                                  shock.waveform.pressure((shock.front - x) / c0);
  const double pbar = p + shock.p_inf;
  if (!(pbar > 0.0))
    throw NumericalError(fmt::format(
        "incident shock: p + p_inf = {} Pa <= 0 at x = {} m, r = {} m (tension beyond the EOS)",
        pbar, x, r));
  const double rho = shock.rho0 * std::pow(pbar / (shock.p0 + shock.p_inf), 1.0 / shock.gamma);
  if (shock.velocity == IncidentVelocity::linear)
    return {rho, (p - shock.p0) / (shock.rho0 * c0), p};
  const double c = std::sqrt(shock.gamma * pbar / rho);
  return {rho, 2.0 * (c - c0) / (shock.gamma - 1.0), p};
}

} // namespace shockfrac::waveform
