// The incident shock as an initial fluid state (physics.md 2.2): the pressure history mapped to
// space by t = (x_f - x)/c0, times g(r); density on the ambient isentrope; velocity from the simple
// wave u = 2 (c - c0)/(gamma - 1) (default) or the linear Eq. 7 u = (p - p0)/(rho0 c0).
#pragma once

#include "core/stiffened_gas.hpp"
#include "waveform/water.hpp"
#include "waveform/waveform.hpp"

namespace shockfrac::waveform {

struct IncidentShock {
  Waveform waveform;
  double front = -3e-3; // m, x_f: shock front position at t = 0
  RadialProfile radial = RadialProfile::none;
  IncidentVelocity velocity = IncidentVelocity::simple_wave;
  Water water{}; // the ambient water ahead of the wave
};

/// Ambient sound speed sqrt(gamma (p0 + p_inf) / rho0) of the shock's water, m/s.
double ambient_sound_speed(const IncidentShock& shock);

/// The pulse occupies [tail, front] with tail = x_f - c0 T (m).
double pulse_tail(const IncidentShock& shock);

/// State (rho, u along +x, p) at axial position x (m) and distance r (m) from the axis; ambient
/// outside the pulse. Throws NumericalError if the pulse drives p + p_inf <= 0.
State1D incident_state(const IncidentShock& shock, double x, double r);

/// The same pulse at time t >= 0 (s) as a right-running simple wave: the initial state carried
/// along the characteristics x = x0 + (u + c)(x0) t (before they cross; after that, the state of
/// the last fixed-point iterate). The free field of the incident wave, e.g. the exterior state of
/// a far-field boundary.
State1D incident_state(const IncidentShock& shock, double x, double r, double t);

} // namespace shockfrac::waveform
