// sigma_1 without trigonometry (principal_stress.hpp) against a long-double Jacobi reference and
// the trigonometric form it replaced: random tensors, repeated eigenvalues, uniaxial, hydrostatic;
// the block form bitwise equal to the scalar one in every lane; the guess polynomial's error.
#include "solid/principal_stress.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>

using namespace shockfrac::solid;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// The closed form used before (acos / cos of the invariants).
double trigonometric(const Sym6& s) {
  const double m = (s[0] + s[1] + s[2]) / 3.0;
  const double a = s[0] - m, b = s[1] - m, c = s[2] - m;
  const double off = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  const double p = (a * a + b * b + c * c + 2.0 * off) / 6.0;
  if (p <= 1e-30 * (m * m) || p == 0.0) return m;
  const double det =
      a * (b * c - s[4] * s[4]) - s[3] * (s[3] * c - s[4] * s[5]) + s[5] * (s[3] * s[4] - b * s[5]);
  const double q = 0.5 * det / (p * std::sqrt(p));
  const double phi = std::acos(q <= -1.0 ? -1.0 : (q >= 1.0 ? 1.0 : q)) / 3.0;
  return m + 2.0 * std::sqrt(p) * std::cos(phi);
}

/// Largest eigenvalue by cyclic Jacobi rotations in long double.
long double jacobi(const Sym6& s) {
  long double A[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
  for (int sweep = 0; sweep < 60; ++sweep)
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (A[p][q] == 0) continue;
        const long double th = (A[q][q] - A[p][p]) / (2 * A[p][q]);
        const long double t = (th >= 0 ? 1 : -1) / (std::fabs(th) + std::sqrt(th * th + 1));
        const long double c = 1 / std::sqrt(t * t + 1), sn = t * c;
        for (int k = 0; k < 3; ++k) {
          const long double kp = A[k][p], kq = A[k][q];
          A[k][p] = c * kp - sn * kq, A[k][q] = sn * kp + c * kq;
        }
        for (int k = 0; k < 3; ++k) {
          const long double pk = A[p][k], qk = A[q][k];
          A[p][k] = c * pk - sn * qk, A[q][k] = sn * pk + c * qk;
        }
      }
  return std::max({A[0][0], A[1][1], A[2][2]});
}

double norm(const Sym6& s) {
  double n = 0.0;
  for (int i = 0; i < 6; ++i) n += (i < 3 ? 1.0 : 2.0) * s[i] * s[i];
  return std::sqrt(n);
}

/// R diag(l) R^T for a random rotation R.
Sym6 rotated(std::array<double, 3> l, std::mt19937_64& rng) {
  std::normal_distribution<double> N;
  double q[4] = {N(rng), N(rng), N(rng), N(rng)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (auto& x : q) x /= n;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  auto entry = [&](int i, int j) {
    return R[i][0] * l[0] * R[j][0] + R[i][1] * l[1] * R[j][1] + R[i][2] * l[2] * R[j][2];
  };
  return {entry(0, 0), entry(1, 1), entry(2, 2), entry(0, 1), entry(1, 2), entry(0, 2)};
}

} // namespace

TEST(PrincipalStress, RandomTensorsMatchTheReferenceToRoundOff) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0, worst_trig = 0.0;
  for (int trial = 0; trial < 50000; ++trial) {
    const double scale = std::pow(10.0, 3.0 * U(rng) + 6.0),
                 mean = trial % 3 == 0 ? 5.0 * U(rng) : 0;
    Sym6 s;
    for (auto& v : s) v = scale * U(rng);
    for (int k = 0; k < 3; ++k) s[k] += scale * mean;
    const double ref = static_cast<double>(jacobi(s)), n = norm(s);
    worst = std::max(worst, std::abs(max_principal(s) - ref) / n);
    worst_trig = std::max(worst_trig, std::abs(trigonometric(s) - ref) / n);
  }
  // Bound: 256 eps of |s|, the invariants' round-off under a mean up to 5x the deviator (the
  // trigonometric form has the same worst case, 4.0e-14).
  EXPECT_LT(worst, 256 * eps) << worst << " " << worst_trig;
  EXPECT_LT(worst, 2.0 * worst_trig + 8 * eps) << worst << " " << worst_trig;
}

TEST(PrincipalStress, RepeatedEigenvaluesAreNoWorseThanTheTrigonometricForm) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0, worst_trig = 0.0;
  for (int trial = 0; trial < 5000; ++trial) {
    const double a = 30e6 * U(rng), b = 30e6 * U(rng);
    // The largest pair equal (the invariants' double root: sqrt(eps) conditioning), the smallest
    // pair equal, a uniaxial and a biaxial state, all rotated.
    const std::array<std::array<double, 3>, 4> cases{
        {{std::max(a, b), std::max(a, b), std::min(a, b)}, {a, b, b}, {a, 0.0, 0.0}, {a, a, 0.0}}};
    for (const auto& l : cases) {
      const Sym6 s = rotated(l, rng);
      const double ref = static_cast<double>(jacobi(s)), n = norm(s);
      const double err = std::abs(max_principal(s) - ref) / n;
      const double err_trig = std::abs(trigonometric(s) - ref) / n;
      worst = std::max(worst, err), worst_trig = std::max(worst_trig, err_trig);
      EXPECT_LT(err, std::max(2.0 * err_trig, 64 * eps)); // tensor by tensor
    }
  }
  EXPECT_LT(worst, 1e-7) << worst; // sqrt(eps), a double root of the cubic: 8.4e-9 for both
  EXPECT_LE(worst, 1.5 * worst_trig) << worst << " " << worst_trig;
}

TEST(PrincipalStress, ExactStatesAreExact) {
  EXPECT_EQ(max_principal({0, 0, 0, 0, 0, 0}), 0.0);
  EXPECT_EQ(max_principal({-1e5, -1e5, -1e5, 0, 0, 0}), -1e5); // hydrostatic
  EXPECT_EQ(max_principal({3e6, 3e6, 3e6, 1e-12, 0, 0}), 3e6); // hydrostatic to round-off
  EXPECT_NEAR(max_principal({20e6, 0, 0, 0, 0, 0}), 20e6, 4 * eps * 20e6);   // uniaxial
  EXPECT_NEAR(max_principal({0, 0, -20e6, 0, 0, 0}), 0.0, 4 * eps * 20e6);   // two zero, largest
  EXPECT_NEAR(max_principal({1e6, -2e6, 5e6, 0, 0, 0}), 5e6, 4 * eps * 5e6); // diagonal
  EXPECT_NEAR(max_principal({0, 0, 0, 7e6, 0, 0}), 7e6, 4 * eps * 7e6);      // pure shear
}

TEST(PrincipalStress, BlockEqualsScalarBitwiseInEveryLane) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> U(-40e6, 40e6);
  for (int round = 0; round < 200; ++round) {
    StressBlock block{};
    std::array<double, max_principal_block> out{};
    for (int i = 0; i < max_principal_block; ++i) {
      Sym6 s{U(rng), U(rng), U(rng), U(rng), U(rng), U(rng)};
      if ((i + round) % 9 == 0) s = rotated({s[0], s[0], s[1]}, rng);
      if ((i + round) % 13 == 0) s = {s[0], s[0], s[0], 0, 0, 0};
      for (int k = 0; k < 6; ++k) block[k][i] = s[k];
    }
    max_principal(block, out);
    for (int i = 0; i < max_principal_block; ++i) {
      const Sym6 s{block[0][i], block[1][i], block[2][i], block[3][i], block[4][i], block[5][i]};
      ASSERT_EQ(out[i], max_principal(s)) << "lane " << i;
    }
  }
}

TEST(PrincipalStress, GuessPolynomialErrorIsAsStated) {
  // y(t) by bisection in long double on y^2 (y + 3) = 4 t^2, y in [0, 1].
  const auto& g = shockfrac::solid::detail::sigma1_guess;
  double worst = 0.0;
  for (int i = 1; i <= 4000; ++i) {
    const long double t = i / 4000.0L;
    long double lo = 0, hi = 1.0000001L;
    for (int k = 0; k < 200; ++k) {
      const long double mid = 0.5L * (lo + hi);
      (mid * mid * (mid + 3) < 4 * t * t ? lo : hi) = mid;
    }
    long double guess = 0;
    for (int k = 8; k >= 0; --k) guess = guess * t + g[k];
    worst = std::max(worst, static_cast<double>(std::abs(guess * t / lo - 1)));
  }
  EXPECT_LT(worst, 5.3e-9);
}
