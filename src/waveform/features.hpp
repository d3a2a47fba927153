// Features of a pressure history (physics.md 2.4): positive peak and its time (the rise time t_r of
// Eq. 25), tensile peak p_max^-, zero crossing. Found by dense sampling plus golden-section search.
#pragma once

#include "waveform/waveform.hpp"

#include <optional>

namespace shockfrac::waveform {

struct WaveformFeatures {
  double p_peak = 0.0; // Pa, largest pressure
  double t_r = 0.0;    // s, time of the largest pressure (Eq. 25)
  double p_min = 0.0;  // Pa, tensile peak (most negative pressure; 0 without tensile phase)
  double t_min = 0.0;  // s, its time (0 without tensile phase)
  std::optional<double> zero_crossing; // s, first downward zero crossing after the peak
  std::optional<double> t_r_approx;    // s, Eq. 24 (Eq. 22 waveforms only)
};

WaveformFeatures features(const Waveform& w);

} // namespace shockfrac::waveform
