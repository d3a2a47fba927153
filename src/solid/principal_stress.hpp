// The maximum principal stress sigma_1 (physics.md 1.4, 6.1) of a symmetric 3x3 tensor without
// trigonometry, one tensor or a block of them (vectorised), and the cheap bounds of the hot loop.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace shockfrac::solid {

/// Symmetric stress or strain in Voigt order (xx, yy, zz, xy, yz, xz); strains with tensor (not
/// engineering) shear. Axisymmetric: (xx, rr, tt, xr, 0, 0); 1D: (xx, yy = zz lateral, 0...).
using Sym6 = std::array<double, 6>;

namespace detail {
// y(t) / t on t in [0, 1], y the root in [0, 1] of y^2 (y + 3) = 4 t^2: the interpolant of degree
// 8 at Chebyshev nodes, in powers of t; relative error below 5.3e-9 (tests/unit/solid).
inline constexpr std::array<double, 9> sigma1_guess{
    1.1547005323485178,   -0.22222124024675682,  0.10688985007493006,
    -0.06555387307723033, 0.04412056059795379,   -0.028823969638743195,
    0.015565445379201301, -0.005655933975626107, 0.0009786318508221779};
} // namespace detail

/// Largest eigenvalue of a symmetric 3x3 tensor (Pa in, Pa out). With mean m and deviator d of
/// p = |d|^2 / 6, sigma_1 = m + sqrt(p) x, x in [1, 2] the largest root of x^3 - 3 x = 2 q,
/// q = det d / (2 p^1.5) (the trigonometric form's 2 cos(acos(q) / 3)). With x = 1 + y:
/// y^2 (y + 3) = 2 (1 + q), smooth in t = sqrt((1 + q) / 2); a polynomial guess in t and one
/// Newton step (relative error squared: below 2e-17) give y. Without branches (only selects
/// of computed values), so that a loop over tensors vectorises.
inline double max_principal(const Sym6& s) {
  const double m = (s[0] + s[1] + s[2]) / 3.0;
  const double a = s[0] - m, b = s[1] - m, c = s[2] - m;
  const double off = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  const double p = (a * a + b * b + c * c + 2.0 * off) / 6.0;
  const double det =
      a * (b * c - s[4] * s[4]) - s[3] * (s[3] * c - s[4] * s[5]) + s[5] * (s[3] * s[4] - b * s[5]);
  const double ps = p + 1e-200, r = std::sqrt(ps);   // = p above 1e-184; p = 0: det = 0, q finite
  const double q2 = 2.0 + det / (ps * r);            // 2 (1 + q), in [0, 4] but for round-off
  const double four_tau = 0.5 * (q2 + std::abs(q2)); // max(q2, 0), without a branch
  const double t = 0.5 * std::sqrt(four_tau);
  const auto& g = detail::sigma1_guess;
  double y =
      ((((((((g[8] * t + g[7]) * t + g[6]) * t + g[5]) * t + g[4]) * t + g[3]) * t + g[2]) * t +
        g[1]) *
           t +
       g[0]) *
      t;
  const double h = y * y * (y + 3.0) - four_tau, dh = 3.0 * y * (y + 2.0); // h = dh = 0 at t = 0
  y -= h / (dh + 1e-300);
  const double scale = p > 1e-30 * (m * m) ? r : 0.0; // else hydrostatic to round-off: m
  return m + scale * (1.0 + y);
}

/// sigma_1 of a block of tensors in structure-of-arrays form, s[k][i] component k of tensor i
/// (vectorised). Every lane is computed (pad the unused ones): a tensor gets the same bits in any
/// lane, the same as the scalar max_principal's (tested).
inline constexpr int max_principal_block = 64;
using StressBlock = std::array<std::array<double, max_principal_block>, 6>;
void max_principal(const StressBlock& s, std::array<double, max_principal_block>& sigma1);

/// Axisymmetric sigma_1: max of the (x, r) block's eigenvalues and sigma_tt.
inline double max_principal_axi(const Sym6& s) {
  const double c = 0.5 * (s[0] + s[1]);
  const double r = std::sqrt(0.25 * (s[0] - s[1]) * (s[0] - s[1]) + s[3] * s[3]);
  return std::max(c + r, s[2]);
}

/// An upper bound of sigma_1 exceeds `threshold`? (sigma_1 <= mean + sqrt(2/3 |dev|^2)); cheap,
/// no sqrt, used to skip the exact eigenvalue in the hot loop.
inline bool max_principal_may_exceed(const Sym6& s, double threshold) {
  const double m = (s[0] + s[1] + s[2]) / 3.0;
  const double gap = threshold - m;
  if (gap < 0.0) return true;
  const double a = s[0] - m, b = s[1] - m, c = s[2] - m;
  const double dev2 = a * a + b * b + c * c + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
  return (2.0 / 3.0) * dev2 > gap * gap;
}

} // namespace shockfrac::solid
