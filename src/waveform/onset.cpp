// Onset of a measured trace's rise (see onset.hpp).
#include "waveform/onset.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::waveform {
namespace {

struct Moments {
  double mean = 0.0, deviation = 0.0;
};

Moments moments(const std::vector<double>& p, std::size_t end) {
  Moments m;
  if (end == 0) return m;
  for (std::size_t i = 0; i < end; ++i) m.mean += p[i];
  m.mean /= static_cast<double>(end);
  for (std::size_t i = 0; i < end; ++i) m.deviation += (p[i] - m.mean) * (p[i] - m.mean);
  m.deviation = std::sqrt(m.deviation / static_cast<double>(end));
  return m;
}

void fill_baseline(TraceOnset& onset, const TraceSamples& s) {
  const Moments b = moments(s.p, onset.trimmed);
  onset.baseline_mean = b.mean, onset.baseline_noise = b.deviation;
  onset.baseline = onset.time - s.t.front();
}

} // namespace

TraceOnset find_onset(const TraceSamples& s) {
  const auto& p = s.p;
  const auto peak = std::max_element(p.begin(), p.end());
  if (peak == p.end() || !(*peak > 0.0))
    throw InputError("onset: auto: the trace has no positive pressure to find a rise in");
  // First sample at 10 % of the peak: everything before it is the baseline and the rise's toe.
  const auto rise = static_cast<std::size_t>(
      std::find_if(p.begin(), p.end(), [&](double v) { return v >= 0.1 * *peak; }) - p.begin());
  TraceOnset onset;
  onset.automatic = true;
  const Moments base = moments(p, rise / 2);
  onset.threshold = base.mean + std::max(onset_noise_multiple * base.deviation,
                                         onset_peak_fraction * (*peak - base.mean));
  std::size_t k = rise;
  while (k > 0 && p[k - 1] > onset.threshold) --k; // back down the rise to the baseline
  onset.trimmed = k > 0 ? k - 1 : 0;               // the last baseline sample is the origin
  onset.time = s.t[onset.trimmed];
  fill_baseline(onset, s);
  return onset;
}

TraceOnset onset_at(const TraceSamples& s, double time) {
  if (!(time >= s.t.front() && time < s.t.back()))
    throw InputError(fmt::format("onset: got {:.6g} us, expected a time from the first sample "
                                 "({:.6g} us) to before the last ({:.6g} us)",
                                 time * 1e6, s.t.front() * 1e6, s.t.back() * 1e6));
  TraceOnset onset;
  onset.time = time;
  onset.trimmed =
      static_cast<std::size_t>(std::lower_bound(s.t.begin(), s.t.end(), time) - s.t.begin());
  fill_baseline(onset, s);
  return onset;
}

TraceSamples trim_to_onset(const TraceSamples& s, const TraceOnset& onset) {
  const std::size_t k = onset.trimmed;
  TraceSamples out;
  if (k > 0 && s.t[k] > onset.time) { // the onset falls between samples k-1 and k
    const double w = (onset.time - s.t[k - 1]) / (s.t[k] - s.t[k - 1]);
    out.t.push_back(onset.time);
    out.p.push_back((1.0 - w) * s.p[k - 1] + w * s.p[k]);
  }
  out.t.insert(out.t.end(), s.t.begin() + static_cast<std::ptrdiff_t>(k), s.t.end());
  out.p.insert(out.p.end(), s.p.begin() + static_cast<std::ptrdiff_t>(k), s.p.end());
  return out;
}

std::string describe(const TraceOnset& onset) {
  std::string text = fmt::format("onset at t = {:.4g} us of the trace", onset.time * 1e6);
  if (onset.automatic)
    text += fmt::format(" (auto: first rise above {:.4g} MPa)", onset.threshold * 1e-6);
  if (onset.trimmed == 0) return text + ", no baseline trimmed";
  return text + fmt::format(", trimmed baseline: {:.4g} us ({} samples, mean {:.4g} MPa, noise "
                            "{:.4g} MPa rms)",
                            onset.baseline * 1e6, onset.trimmed, onset.baseline_mean * 1e-6,
                            onset.baseline_noise * 1e-6);
}

} // namespace shockfrac::waveform
