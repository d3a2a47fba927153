// Not-a-knot cubic spline (second-derivative form, tridiagonal after eliminating the end values)
// and linear interpolation.
#include "waveform/interpolant.hpp"

#include <algorithm>
#include <cassert>

namespace shockfrac::waveform {
namespace {

// Second derivatives M_i of the not-a-knot spline. Interior rows:
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),  d_i = slope of
//   piece i;
// not-a-knot (third derivative continuous at x_1 and x_{n-2}) gives M_0 and M_{n-1} in terms of
// their neighbours, which are substituted into the first and last interior rows.
std::vector<double> not_a_knot_moments(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) h[i] = x[i + 1] - x[i], d[i] = (y[i + 1] - y[i]) / h[i];
  if (n == 3) { // one parabola: constant second derivative
    const double c = 2.0 * (d[1] - d[0]) / (h[0] + h[1]);
    return {c, c, c};
  }
  const std::size_t k = n - 2; // unknowns M_1 .. M_{n-2}
  std::vector<double> lower(k, 0.0), diag(k), upper(k, 0.0), rhs(k);
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t i = j + 1;
    lower[j] = h[i - 1], diag[j] = 2.0 * (h[i - 1] + h[i]), upper[j] = h[i];
    rhs[j] = 6.0 * (d[i] - d[i - 1]);
  }
  // M_0 = ((h0 + h1) M_1 - h0 M_2) / h1
  diag[0] += h[0] * (h[0] + h[1]) / h[1];
  upper[0] -= h[0] * h[0] / h[1];
  // M_{n-1} = ((h_{n-2} + h_{n-3}) M_{n-2} - h_{n-2} M_{n-3}) / h_{n-3}
  const double ha = h[n - 3], hb = h[n - 2];
  diag[k - 1] += hb * (ha + hb) / ha;
  lower[k - 1] -= hb * hb / ha;
  // Thomas algorithm (k == 2 reduces to a 2x2 system, handled by the same sweep).
  for (std::size_t j = 1; j < k; ++j) {
    const double w = lower[j] / diag[j - 1];
    diag[j] -= w * upper[j - 1];
    rhs[j] -= w * rhs[j - 1];
  }
  std::vector<double> inner(k);
  inner[k - 1] = rhs[k - 1] / diag[k - 1];
  for (std::size_t j = k - 1; j-- > 0;) inner[j] = (rhs[j] - upper[j] * inner[j + 1]) / diag[j];
  for (std::size_t j = 0; j < k; ++j) m[j + 1] = inner[j];
  m[0] = ((h[0] + h[1]) * m[1] - h[0] * m[2]) / h[1];
  m[n - 1] = ((ha + hb) * m[n - 2] - hb * m[n - 3]) / ha;
  return m;
}

} // namespace

Interpolant::Interpolant(std::vector<double> x, std::vector<double> y, Interpolation kind)
    : x_(std::move(x)), y_(std::move(y)), kind_(kind) {
  assert(x_.size() == y_.size() && x_.size() >= 2);
  if (kind_ == Interpolation::spline) m_ = not_a_knot_moments(x_, y_);
}

double Interpolant::operator()(double x) const {
  const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
  const std::size_t i = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  const double linear = a * y_[i] + b * y_[i + 1];
  if (kind_ == Interpolation::linear) return linear;
  return linear + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
}

} // namespace shockfrac::waveform
