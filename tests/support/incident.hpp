// Test support: the incident wave of shock options, its waveform built here as src/run builds
// it once for a run.
#pragma once

#include "fluid/initial_conditions.hpp"
#include "waveform/waveform.hpp"

#include <optional>

namespace shockfrac::test {

inline std::optional<waveform::IncidentShock> incident(const fluid::FluidOptions& o,
                                                       const fluid::ShockOptions& shock) {
  return fluid::incident_wave(o, shock, waveform::make_waveform(shock.waveform));
}

} // namespace shockfrac::test
