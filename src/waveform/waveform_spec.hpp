// What a case file says about an incident waveform (physics.md 2.3-2.4); make_waveform builds it.
#pragma once

#include <optional>
#include <string>

namespace shockfrac::waveform {

enum class Interpolation { spline, linear };

/// The case file's `waveform:` block. Exactly one source: a preset, a trace, or Eq. 22's
/// parameters. Defaults: the validation experiment's approximation (em-lithotripter,
/// physics.md 2.5).
struct WaveformSpec {
  std::string preset; // "SW-A1".."SW-A5", "SW-B1".."SW-B8", "em-lithotripter"; empty = none
  std::string trace;  // CSV of a measured trace; empty = none
  Interpolation interpolation = Interpolation::spline;
  double alpha = 1.45;             // Eq. 22 decay
  double beta = 4.6;               // Eq. 22 tensile-phase shape (>= 1)
  double t1 = 0.00217;             // Eq. 22 rise parameter t1_bar (dimensionless)
  double duration = 10e-6;         // T, s
  double p_max = 52e6;             // Pa
  double scale = 1.0;              // factor on pressure
  bool truncate_tensile = false;   // p clipped at 0 from the first zero crossing on
  std::string trace_time_unit;     // units of a trace whose header has none: s | ms | us | ns
  std::string trace_pressure_unit; // Pa | kPa | MPa | bar (a trace needs units: header or these)
  bool onset_auto = false;         // trace: t = 0 at the rise found above the baseline's noise
  std::optional<double>
      onset_time; // trace: t = 0 at this time of the trace (s); neither: 1st sample
};

/// Throws OptionError for a value out of range, its key relative to the `waveform:` block
/// ("beta"): the block sits at shock.waveform and at solid.load.waveform, and io adds the path.
void validate(const WaveformSpec& spec);

/// Radial amplitude profile g(r) of the incident wave (physics.md 2.2).
enum class RadialProfile { none, lithotripter_focal };

/// Particle velocity of the initial pulse: simple wave (default) or the linear Eq. 7.
enum class IncidentVelocity { simple_wave, linear };

} // namespace shockfrac::waveform
