// Fitting Eq. 22 (physics.md 2.4): least squares on a measured trace, or to target features
// (tensile peak, rise time, zero crossing, E_p). Eigen's Levenberg-Marquardt (MINPACK lmdif).
#pragma once

#include "waveform/acoustic_energy.hpp"
#include "waveform/eq22_model.hpp"
#include "waveform/trace.hpp"

#include <optional>

namespace shockfrac::waveform {

struct TraceFitOptions {
  std::optional<double> duration; // T (s); default: the trace's span (first to last sample)
  std::optional<double> p_max;    // Pa; given: held fixed; default: fitted with the shape
};

/// Trace fits whose rms misfit (of p_max) exceeds this are reported with a warning: 1 % noise
/// gives about 0.01, a wrong onset, unit or a wave unlike Eq. 22 gives 0.1 and more.
inline constexpr double fit_misfit_warning_level = 0.05;

struct FitResult {
  Eq22Params params;
  double duration = 0.0; // s
  double p_max = 0.0;    // Pa
  double rms = 0.0;      // root-mean-square residual / p_max (trace fit) or of the feature misfits
  int evaluations = 0;
  bool converged = false;
};

/// Least-squares fit of (alpha, beta, t1_bar) (and p_max unless given) to the samples; the time
/// origin is the first sample. Throws InputError for unusable traces (no positive peak).
FitResult fit_trace(const TraceSamples& samples, const TraceFitOptions& options = {});

/// Target features; each given one adds an equation. alpha and beta are always free, t1 only when
/// t_r is given (else held at initial.t1). Needs at least as many targets as free parameters.
struct FeatureTargets {
  double p_max = 20e6;                 // Pa
  double duration = 10e-6;             // s
  std::optional<double> p_min;         // Pa, tensile peak (negative)
  std::optional<double> t_r;           // s, rise time (Eq. 25)
  std::optional<double> zero_crossing; // s
  std::optional<double> E_p;           // J, over `diameter` with `profile`
  double diameter = 9.43e-3;           // m
  RadialProfile profile = RadialProfile::none;
  Water water{};
  Eq22Params initial{2.0, 5.0, 0.00217};
};

FitResult fit_features(const FeatureTargets& targets);

} // namespace shockfrac::waveform
