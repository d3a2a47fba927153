// Interpolation of sampled data (measured traces, physics.md 2.3): a not-a-knot cubic spline
// (default) or piecewise-linear. Not-a-knot rather than natural: it reproduces any cubic exactly
// and keeps fourth-order accuracy up to the ends, where a natural spline's zero-curvature end
// condition drops to second order (a shock trace has large curvature at its ends).
#pragma once

#include "waveform/waveform_spec.hpp"

#include <span>
#include <vector>

namespace shockfrac::waveform {

class Interpolant {
public:
  /// x strictly increasing, x.size() == y.size() >= 2 (asserted; validate input beforehand).
  /// The spline needs 4 points; with 3 it is the parabola through them, with 2 the line.
  Interpolant(std::vector<double> x, std::vector<double> y, Interpolation kind);

  /// Value at x; outside [x.front(), x.back()] the end piece is extended.
  double operator()(double x) const;

  std::span<const double> knots() const { return x_; }
  std::span<const double> values() const { return y_; }
  Interpolation kind() const { return kind_; }

private:
  std::vector<double> x_, y_;
  std::vector<double> m_; // second derivatives at the knots (spline only)
  Interpolation kind_;
};

} // namespace shockfrac::waveform
