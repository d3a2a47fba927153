// Preset table (physics.md 2.4 Table 2, the magnitude series, and 2.5).
#include "waveform/presets.hpp"

#include <array>

namespace shockfrac::waveform {
namespace {

struct Preset {
  std::string_view name;
  double alpha, beta, p_max, scale;
};

constexpr double series_p_max = 20e6; // Pa, Table 2
constexpr std::array presets{
    Preset{"SW-A1", 6.0, 1.0, series_p_max, 1.0},  Preset{"SW-A2", 2.25, 4.0, series_p_max, 1.0},
    Preset{"SW-A3", 2.0, 4.8, series_p_max, 1.0},  Preset{"SW-A4", 2.3, 5.8, series_p_max, 1.0},
    Preset{"SW-A5", 3.0, 7.4, series_p_max, 1.0},  Preset{"SW-B1", 2.3, 5.8, series_p_max, 1.5},
    Preset{"SW-B2", 2.3, 5.8, series_p_max, 1.25}, Preset{"SW-B3", 2.3, 5.8, series_p_max, 0.75},
    Preset{"SW-B4", 2.3, 5.8, series_p_max, 0.5},  Preset{"SW-B5", 6.0, 1.0, series_p_max, 1.5},
    Preset{"SW-B6", 6.0, 1.0, series_p_max, 1.25}, Preset{"SW-B7", 6.0, 1.0, series_p_max, 0.75},
    Preset{"SW-B8", 6.0, 1.0, series_p_max, 0.5},  Preset{"em-lithotripter", 1.45, 4.6, 52e6, 1.0},
};

} // namespace

std::optional<WaveformSpec> preset_spec(std::string_view name) {
  for (const auto& p : presets) {
    if (p.name != name) continue;
    WaveformSpec spec;
    spec.alpha = p.alpha, spec.beta = p.beta, spec.t1 = 0.00217, spec.duration = 10e-6;
    spec.p_max = p.p_max, spec.scale = p.scale;
    return spec;
  }
  return std::nullopt;
}

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& p : presets) v.emplace_back(p.name);
    return v;
  }();
  return names;
}

} // namespace shockfrac::waveform
