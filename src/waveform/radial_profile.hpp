// Radial amplitude g(r) of the incident wave (physics.md 2.2, Eq. 17 of the paper).
#pragma once

#include "waveform/waveform_spec.hpp"

#include <optional>
#include <string_view>

namespace shockfrac::waveform {

/// Radius (m) beyond which the lithotripter quartic is held constant.
inline constexpr double lithotripter_hold_radius = 12e-3;

/// g(r), r in m (distance from the axis): none -> 1; lithotripter_focal -> the quartic in r/mm,
/// held at g(12 mm) beyond 12 mm, never below 0.
double radial_amplitude(RadialProfile profile, double r);

/// "none" | "lithotripter_focal" <-> the enum.
std::optional<RadialProfile> parse_radial_profile(std::string_view name);
std::string_view to_string(RadialProfile profile);

} // namespace shockfrac::waveform
