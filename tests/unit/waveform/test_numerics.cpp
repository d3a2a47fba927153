// Quadrature and golden-section search against closed forms.
#include "waveform/numerics.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace sw = shockfrac::waveform;

TEST(Quadrature, GaussKronrodExactnessDegrees) {
  // Gauss 7 is exact to degree 13, Kronrod 15 to degree 22 (on [0, 2]: integral x^k =
  // 2^(k+1)/(k+1)).
  for (int k = 0; k <= 22; ++k) {
    SCOPED_TRACE(k);
    const auto f = [k](double x) { return std::pow(x, k); };
    const double exact = std::pow(2.0, k + 1) / (k + 1);
    EXPECT_NEAR(sw::gauss_kronrod15(f, 0.0, 2.0), exact, 1e-13 * exact);
    if (k <= 13) {
      EXPECT_NEAR(sw::gauss_legendre7(f, 0.0, 2.0), exact, 1e-13 * exact);
    }
  }
  const auto f24 = [](double x) { return std::pow(x, 24); };
  EXPECT_GT(std::abs(sw::gauss_legendre7(f24, 0.0, 2.0) - std::pow(2.0, 25) / 25), 1e-3);
}

TEST(Quadrature, AdaptiveResolvesASharpRise) {
  // integral_0^1 (1 - exp(-x/eps))^2 dx = 1 - 2 eps (1 - e^(-1/eps)) + eps/2 (1 - e^(-2/eps))
  const double eps = 2e-5;
  const auto f = [eps](double x) { return std::pow(-std::expm1(-x / eps), 2); };
  const double exact =
      1.0 - 2.0 * eps * (1.0 - std::exp(-1.0 / eps)) + 0.5 * eps * (1.0 - std::exp(-2.0 / eps));
  EXPECT_NEAR(sw::integrate(f, 0.0, 1.0, 1e-12), exact, 1e-11);
  const std::vector<double> points{0.0, 1e-4, 0.5, 1.0};
  EXPECT_NEAR(sw::integrate_piecewise(f, points, 1e-12), exact, 1e-11);
}

TEST(GoldenSection, FindsTheMaximum) {
  EXPECT_NEAR(sw::golden_max([](double x) { return -(x - 0.3) * (x - 0.3); }, 0.0, 1.0), 0.3, 1e-7);
  EXPECT_NEAR(sw::golden_max([](double x) { return std::sin(x); }, 0.0, 3.0), M_PI / 2, 1e-7);
}
