// Where a measured trace's rise begins (physics.md 2.3): the pre-trigger baseline before it is cut
// off so that t = 0 is the wave's onset. `onset: auto` finds it by a threshold on the baseline's
// noise; an explicit time is taken as given.
#pragma once

#include "waveform/trace.hpp"

#include <cstddef>
#include <string>

namespace shockfrac::waveform {

struct TraceOnset {
  double time = 0.0;           // s, on the trace's own time axis
  std::size_t trimmed = 0;     // samples before it (the trimmed baseline)
  double baseline = 0.0;       // s, the trimmed span: onset - first sample
  double baseline_mean = 0.0;  // Pa, mean of the trimmed samples
  double baseline_noise = 0.0; // Pa, their standard deviation
  double threshold = 0.0;      // Pa, the level the rise crosses (automatic onsets)
  bool automatic = false;
};

/// Noise multiple of the automatic threshold: mean + 5 sigma of the baseline, at least 1 % of the
/// peak above the mean.
inline constexpr double onset_noise_multiple = 5.0;
inline constexpr double onset_peak_fraction = 0.01;

/// The rise's onset: the last sample at or below the threshold before the trace first reaches 10 %
/// of its peak; the baseline is the first half of the samples before that. A trace that rises from
/// its first samples has its onset there. Throws InputError for a trace with no positive peak.
TraceOnset find_onset(const TraceSamples& samples);

/// The onset at a given time; throws InputError unless it lies in [first sample, last sample).
TraceOnset onset_at(const TraceSamples& samples, double time);

/// The samples from the onset on (a sample interpolated at the onset when it falls between two).
TraceSamples trim_to_onset(const TraceSamples& samples, const TraceOnset& onset);

/// One line for logs: "onset 1.002 us (auto: threshold 0.51 MPa), trimmed baseline 1.002 us, ...".
std::string describe(const TraceOnset& onset);

} // namespace shockfrac::waveform
