// Named waveforms of physics.md 2.4-2.5: SW-A1..A5 (shape series), SW-B1..B8 (magnitude series:
// SW-A4 and SW-A1 times 1.5, 1.25, 0.75, 0.5) and em-lithotripter (the experiment's approximation).
#pragma once

#include "waveform/waveform_spec.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shockfrac::waveform {

/// The Eq. 22 spec of a preset (B-series as their A-series base with `scale`), or none.
std::optional<WaveformSpec> preset_spec(std::string_view name);

/// Every preset name, in the order of physics.md: SW-A1..A5, SW-B1..B8, em-lithotripter.
const std::vector<std::string>& preset_names();

} // namespace shockfrac::waveform
