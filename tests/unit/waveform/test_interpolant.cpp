// The not-a-knot cubic spline: exact for cubics, fourth order on smooth data; linear option.
#include "waveform/interpolant.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace sw = shockfrac::waveform;

namespace {

double cubic(double x) {
  return 0.7 * x * x * x - 2.0 * x * x + 0.3 * x - 1.1;
}
double smooth(double x) {
  return std::sin(3.0 * x) * std::exp(-x);
}

double max_error(int n, double (*f)(double)) {
  std::vector<double> x(n + 1), y(n + 1);
  for (int i = 0; i <= n; ++i) x[i] = 2.0 * i / n, y[i] = f(x[i]);
  const sw::Interpolant s(x, y, sw::Interpolation::spline);
  double e = 0.0;
  for (int i = 0; i <= 20000; ++i)
    e = std::max(e, std::abs(s(2.0 * i / 20000) - f(2.0 * i / 20000)));
  return e;
}

} // namespace

TEST(Spline, ReproducesACubicExactlyOnAnIrregularGrid) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.05, 0.4);
  for (int n : {4, 5, 9, 40}) {
    SCOPED_TRACE(n);
    std::vector<double> x{-1.0}, y;
    for (int i = 1; i < n; ++i) x.push_back(x.back() + gap(rng));
    for (double xi : x) y.push_back(cubic(xi));
    const sw::Interpolant s(x, y, sw::Interpolation::spline);
    for (int i = 0; i <= 1000; ++i) {
      const double xi = x.front() + (x.back() - x.front()) * i / 1000.0;
      EXPECT_NEAR(s(xi), cubic(xi), 1e-12 * std::max(1.0, std::abs(cubic(xi))));
    }
  }
}

TEST(Spline, ThreePointsGiveTheParabola) {
  const auto q = [](double x) { return 2.0 * x * x - x + 0.5; };
  const sw::Interpolant s({0.0, 0.3, 1.0}, {q(0.0), q(0.3), q(1.0)}, sw::Interpolation::spline);
  for (double x : {0.1, 0.5, 0.9}) EXPECT_NEAR(s(x), q(x), 1e-14);
}

TEST(Spline, FourthOrderConvergenceOnASmoothTrace) {
  // Observed: 4.0 (n = 20 -> 320).
  double previous = max_error(20, smooth);
  for (int n : {40, 80, 160, 320}) {
    const double e = max_error(n, smooth);
    const double order = std::log2(previous / e);
    SCOPED_TRACE(n);
    EXPECT_GE(order, 3.8);
    previous = e;
  }
}

TEST(Linear, InterpolatesPiecewiseLinearly) {
  const sw::Interpolant s({0.0, 1.0, 3.0}, {0.0, 10.0, -2.0}, sw::Interpolation::linear);
  EXPECT_DOUBLE_EQ(s(0.5), 5.0);
  EXPECT_DOUBLE_EQ(s(1.0), 10.0);
  EXPECT_DOUBLE_EQ(s(2.0), 4.0);
  EXPECT_DOUBLE_EQ(s(3.0), -2.0);
  // A spline through the same kinked data overshoots; linear does not.
  const sw::Interpolant c({0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 0.0, 1.0, 0.0, 0.0},
                          sw::Interpolation::spline);
  const sw::Interpolant l({0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 0.0, 1.0, 0.0, 0.0},
                          sw::Interpolation::linear);
  EXPECT_NE(c(0.5), 0.0);
  EXPECT_EQ(l(0.5), 0.0);
}
