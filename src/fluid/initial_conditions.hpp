// Initial conditions (physics.md 2.2): uniform ambient, a Riemann split at x0 along x, and the
// incident shock built from the waveform toolkit with the radial profile g(r).
#pragma once

#include "fluid/fluid_options.hpp"
#include "fluid/stiffened_gas.hpp"
#include "waveform/incident_shock.hpp"

#include <array>
#include <functional>
#include <optional>

namespace shockfrac::fluid {

using InitialState = std::function<Primitive(const std::array<double, 3>&)>;

/// The state of `initial` as a function of position (m); `incident`: the wave of an
/// incident_shock initial state. r = sqrt(y^2 + z^2) in 3D, y in axisymmetric and 2D, 0 in 1D.
/// Throws InputError if incident_shock has no incident wave.
InitialState make_initial_state(const FluidOptions& options,
                                const std::optional<waveform::IncidentShock>& incident);

/// The incident wave of an incident_shock initial state (none for the other types, or without
/// shock options): `shock`'s front and profiles through the options' ambient water, carrying
/// `waveform`, the pulse its caller built once from shock->waveform.
std::optional<waveform::IncidentShock>
incident_wave(const FluidOptions& options, const std::optional<ShockOptions>& shock,
              const std::optional<waveform::Waveform>& waveform);

/// Its free field (rho, u, 0, 0, p) at time t (s), with r as in make_initial_state.
Primitive incident_field(const waveform::IncidentShock& wave, Geometry geometry,
                         const std::array<double, 3>& x, double t);

} // namespace shockfrac::fluid
