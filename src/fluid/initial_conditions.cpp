// Initial states as functions of position.
#include "fluid/initial_conditions.hpp"

#include "core/error.hpp"
#include "waveform/incident_shock.hpp"

#include <cmath>

namespace shockfrac::fluid {

InitialState make_initial_state(const FluidOptions& o,
                                const std::optional<waveform::IncidentShock>& incident) {
  const Primitive ambient{o.ambient.rho, 0.0, 0.0, 0.0, o.ambient.p};
  switch (o.initial.type) {
  case InitialType::ambient:
    return [ambient](const std::array<double, 3>&) { return ambient; };
  case InitialType::riemann: {
    const Primitive l{o.initial.left.rho, o.initial.left.u, 0.0, 0.0, o.initial.left.p};
    const Primitive r{o.initial.right.rho, o.initial.right.u, 0.0, 0.0, o.initial.right.p};
    const double x0 = o.initial.x0;
    return [l, r, x0](const std::array<double, 3>& x) { return x[0] < x0 ? l : r; };
  }
  case InitialType::incident_shock: {
    if (!incident)
      throw InputError(
          "fluid.initial: type incident_shock needs a `shock:` block (waveform, front)");
    const waveform::IncidentShock inc = *incident;
    const Geometry g = o.geometry;
    return [inc, g](const std::array<double, 3>& x) { return incident_field(inc, g, x, 0.0); };
  }
  }
  return [ambient](const std::array<double, 3>&) { return ambient; };
}

std::optional<waveform::IncidentShock>
incident_wave(const FluidOptions& o, const std::optional<ShockOptions>& shock,
              const std::optional<waveform::Waveform>& waveform) {
  if (o.initial.type != InitialType::incident_shock || !shock || !waveform) return std::nullopt;
  return waveform::IncidentShock{*waveform, shock->front, shock->radial_profile,
                                 shock->incident_velocity, ambient_water(o)};
}

Primitive incident_field(const waveform::IncidentShock& wave, Geometry g,
                         const std::array<double, 3>& x, double t) {
  const double r = g == Geometry::three_d ? std::hypot(x[1], x[2])
                   : g == Geometry::one_d ? 0.0
                                          : std::abs(x[1]);
  const State1D s = waveform::incident_state(wave, x[0], r, t);
  return Primitive{s.rho, s.u, 0.0, 0.0, s.p};
}

} // namespace shockfrac::fluid
