// Small numerical tools of the waveform module: golden-section maximisation and adaptive
// Gauss-Kronrod (7-15) quadrature. Pointwise callables; no state.
#pragma once

#include <functional>
#include <span>

namespace shockfrac::waveform {

/// Location of the maximum of a unimodal f on [a, b] by golden-section search (to ~1e-14 relative).
double golden_max(const std::function<double(double)>& f, double a, double b);

/// Integral of f over [a, b] by adaptive Gauss-Kronrod 7-15 with relative tolerance rel_tol
/// (and absolute tolerance abs_tol); each subinterval is bisected until its estimate converges.
double integrate(const std::function<double(double)>& f, double a, double b, double rel_tol = 1e-11,
                 double abs_tol = 0.0);

/// Integral of f over [points.front(), points.back()], split at every point (sorted ascending).
double integrate_piecewise(const std::function<double(double)>& f, std::span<const double> points,
                           double rel_tol = 1e-11, double abs_tol = 0.0);

/// Gauss-Kronrod 15-point estimate on one interval (exposed for tests).
double gauss_kronrod15(const std::function<double(double)>& f, double a, double b);

/// The embedded 7-point Gauss-Legendre estimate on one interval (exposed for tests).
double gauss_legendre7(const std::function<double(double)>& f, double a, double b);

} // namespace shockfrac::waveform
