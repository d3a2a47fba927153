// The incident pressure history p_inc(t) (physics.md 2.3): Eq. 22 or a measured trace, scaled and
// optionally with its tensile phase removed; make_waveform builds it from a case's WaveformSpec.
#pragma once

#include "waveform/eq22_model.hpp"
#include "waveform/interpolant.hpp"
#include "waveform/onset.hpp"
#include "waveform/trace.hpp"
#include "waveform/waveform_spec.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace shockfrac::waveform {

/// Gauge pressure history p_inc(t) in Pa, zero outside [0, duration]. A copyable value.
class Waveform {
public:
  /// No wave: p = 0 everywhere, duration 0.
  Waveform() = default;
  /// Eq. 22 with duration T (s) and peak p_max (Pa); validates (InputError).
  static Waveform model(const Eq22Params& params, double duration, double p_max);
  /// A sampled trace; the time origin moves to the first sample. Validates (InputError).
  static Waveform trace(const TraceSamples& samples, Interpolation interpolation);

  /// The same waveform with pressure times factor (> 0).
  Waveform scaled(double factor) const;
  /// The same waveform clipped at 0 from its first zero crossing on (unchanged if it has none).
  Waveform truncated_tensile() const;

  double pressure(double t) const; // Pa, t in s
  double duration() const { return duration_; }
  double scale() const { return scale_; }
  bool is_truncated() const { return truncated_; }

  /// First downward zero crossing after the peak (s), if the waveform has a tensile phase.
  std::optional<double> zero_crossing() const { return zero_crossing_; }
  /// Eq. 22 parameters when the source is the model (none for a trace).
  const std::optional<Eq22Params>& params() const { return params_; }
  /// Eq. 22's p_max (unscaled) or the trace's largest sample (unscaled), Pa.
  double nominal_p_max() const { return p_max_; }
  /// K of Eq. 22 (model only; 0 for a trace).
  double K() const { return K_; }
  /// Sorted times in [0, duration] where the waveform changes character (ends, the rise, the zero
  /// crossing, trace knots): quadrature and searches split there.
  std::span<const double> breakpoints() const { return breakpoints_; }

private:
  double base_pressure(double t) const;

  std::optional<Eq22Params> params_;
  std::optional<Interpolant> interpolant_;
  double K_ = 0.0;
  double p_max_ = 0.0;
  double duration_ = 0.0;
  double scale_ = 1.0;
  bool truncated_ = false;
  std::optional<double> zero_crossing_;
  std::vector<double> breakpoints_;
};

/// A spec's trace as read, from its onset on (`onset` says where, when the spec gives one).
struct LoadedTrace {
  TraceSamples samples;
  std::optional<TraceOnset> onset;
};
LoadedTrace load_trace(const WaveformSpec& spec);

/// Builds the waveform a spec describes: exactly one of preset, trace or Eq. 22's parameters, then
/// scale and truncation. Throws InputError naming the offending key.
Waveform make_waveform(const WaveformSpec& spec);

} // namespace shockfrac::waveform
