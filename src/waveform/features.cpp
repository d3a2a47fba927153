// Peak, rise time, tensile peak: sampling at the breakpoints, 20000 uniform points and 4000 in the
// first 2 % of T (the rise), then golden-section refinement between the neighbours of the best
// sample.
#include "waveform/features.hpp"

#include "waveform/numerics.hpp"

#include <algorithm>

namespace shockfrac::waveform {
namespace {

std::vector<double> sample_times(const Waveform& w) {
  const double T = w.duration();
  std::vector<double> t(w.breakpoints().begin(), w.breakpoints().end());
  constexpr int uniform = 20000, rise = 4000;
  for (int i = 0; i <= uniform; ++i) t.push_back(T * i / uniform);
  for (int i = 1; i < rise; ++i) t.push_back(0.02 * T * i / rise);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

// Refines the extremum of sign * p near sample i of t.
double refine(const Waveform& w, const std::vector<double>& t, std::size_t i, double sign) {
  const double lo = i > 0 ? t[i - 1] : t[i];
  const double hi = i + 1 < t.size() ? t[i + 1] : t[i];
  const double x = golden_max([&](double s) { return sign * w.pressure(s); }, lo, hi);
  return sign * w.pressure(x) >= sign * w.pressure(t[i]) ? x : t[i];
}

} // namespace

WaveformFeatures features(const Waveform& w) {
  const auto t = sample_times(w);
  std::size_t imax = 0, imin = 0;
  double pmax = w.pressure(t[0]), pmin = pmax;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double p = w.pressure(t[i]);
    if (p > pmax) pmax = p, imax = i;
    if (p < pmin) pmin = p, imin = i;
  }
  WaveformFeatures f;
  f.t_r = refine(w, t, imax, 1.0);
  f.p_peak = w.pressure(f.t_r);
  if (pmin < 0.0) {
    f.t_min = refine(w, t, imin, -1.0);
    f.p_min = w.pressure(f.t_min);
  }
  f.zero_crossing = w.zero_crossing();
  if (const auto& p = w.params()) f.t_r_approx = eq22_rise_time_bar_approx(*p) * w.duration();
  return f;
}

} // namespace shockfrac::waveform
