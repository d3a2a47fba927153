// The lithotripter focal-zone fit g(r) (physics.md 2.2).
#include "waveform/radial_profile.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::waveform {

double radial_amplitude(RadialProfile profile, double r) {
  if (profile == RadialProfile::none) return 1.0;
  const double mm = std::min(std::abs(r), lithotripter_hold_radius) * 1e3;
  const double g = (((-5.0e-5 * mm + 1.04e-3) * mm + 1.65e-3) * mm - 1.55e-1) * mm + 1.0;
  return std::max(g, 0.0);
}

std::optional<RadialProfile> parse_radial_profile(std::string_view name) {
  if (name == "none") return RadialProfile::none;
  if (name == "lithotripter_focal") return RadialProfile::lithotripter_focal;
  return std::nullopt;
}

std::string_view to_string(RadialProfile profile) {
  return profile == RadialProfile::none ? "none" : "lithotripter_focal";
}

} // namespace shockfrac::waveform
