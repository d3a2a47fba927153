// The case's incident waveform, built once here (a trace file is read here) and passed down as a
// value: to the fluid's incident wave and to the coupled run's summary.
#pragma once

#include "io/case_options.hpp"
#include "waveform/waveform.hpp"

#include <optional>

namespace shockfrac::run {

/// The pulse of the case's shock block; none without one.
std::optional<waveform::Waveform> incident_waveform(const io::CaseOptions& options);

} // namespace shockfrac::run
