// The phenomenological waveform model, physics.md 2.4: Eq. 22 (p_bar), its normalisation K, the
// rise time Eq. 25 and its small-rise approximation Eq. 24. Dimensionless time t_bar = t / T.
#pragma once

namespace shockfrac::waveform {

/// Shape parameters of Eq. 22 (dimensionless): alpha decay, beta >= 1 tensile shape, t1 = t1_bar.
struct Eq22Params {
  double alpha = 1.45;
  double beta = 4.6;
  double t1 = 0.00217;
};

/// Throws InputError unless alpha is finite, beta >= 1 and t1 > 0 (all finite).
void validate(const Eq22Params& params);

/// The bracket of Eq. 22 without K: (1 - exp(-tau/t1)) exp(-alpha tau) ((beta-1) tau^2 - beta tau +
/// 1).
double eq22_bracket(const Eq22Params& params, double tau);

/// K = 1 / max over [0, 1) of the bracket (dense sampling, then golden-section refinement).
double eq22_K(const Eq22Params& params);

/// argmax over [0, 1] of the bracket: t_r / T of Eq. 25.
double eq22_rise_time_bar(const Eq22Params& params);

/// Eq. 24: t_r_bar ~= -t1 ln(t1 (alpha+beta) / (t1 (alpha+beta) + 1)).
double eq22_rise_time_bar_approx(const Eq22Params& params);

/// First zero of p_bar inside (0, 1): 1/(beta-1) when beta > 2, else none (returns a negative
/// value).
double eq22_zero_crossing_bar(const Eq22Params& params);

/// p_bar(tau) = K * bracket(tau) for tau in [0, 1], 0 outside (K passed to avoid recomputing it).
double eq22_pbar(const Eq22Params& params, double K, double tau);

} // namespace shockfrac::waveform
