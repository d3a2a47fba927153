// Statistical specimens (physics.md 6.5): the Weibull sample's median and modulus within their
// sampling error, the correlated field's unit variance and autocorrelation, independence of the
// thread count and of the box, and the per-element threshold driving the damage rate.
#include "solid/solid_model.hpp"
#include "solid/strength_field.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

constexpr double median = 16.3e6, modulus = 10.0;

/// n centroids on a line, 1 um apart (independent draws are keyed by position).
std::vector<Vec3> line_of_points(std::size_t n) {
  std::vector<Vec3> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = {1e-6 * static_cast<double>(i), 0.0, 0.0};
  return x;
}

StrengthScatter weibull(double lc, std::uint64_t seed = 1) {
  return {StrengthDistribution::weibull, modulus, lc, seed};
}

double sample_median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

} // namespace

TEST(StrengthField, WeibullQuantileHasTheMedianAndTheModulus) {
  EXPECT_NEAR(weibull_quantile(median, modulus, 0.5), median, 1e-9 * median);
  // F(x) = 1 - exp(-(x / lambda)^m): ln(-ln(1 - F)) is m ln x + const.
  const double x1 = weibull_quantile(median, modulus, 0.1), x2 = weibull_quantile(median, 4, 0.9);
  EXPECT_NEAR(std::log(-std::log(0.9)), modulus * std::log(x1 / median) + std::log(std::log(2.0)),
              1e-12);
  EXPECT_NEAR(std::log(-std::log(0.1)), 4 * std::log(x2 / median) + std::log(std::log(2.0)), 1e-12);
}

TEST(StrengthField, IndependentSampleRecoversMedianAndModulusWithinSamplingError) {
  const std::size_t n = 100000;
  const auto x = line_of_points(n);
  const auto s = element_strengths(x, 1, median, weibull(0.0));
  // Sample median: standard error 1 / (2 f(median) sqrt(n)), f(median) = m ln2 / (2 median).
  const double se_median = median / (modulus * std::numbers::ln2 * std::sqrt(double(n)));
  EXPECT_NEAR(sample_median(s), median, 4.0 * se_median);
  // ln x is Gumbel-distributed with standard deviation pi / (m sqrt 6); the sample standard
  // deviation's relative error is sqrt((kurtosis - 1) / (4 n)), kurtosis 5.4.
  double mean = 0.0, var = 0.0;
  for (double v : s) mean += std::log(v) / n;
  for (double v : s) var += (std::log(v) - mean) * (std::log(v) - mean) / (n - 1);
  const double m_hat = std::numbers::pi / (std::sqrt(6.0 * var));
  EXPECT_NEAR(m_hat / modulus, 1.0, 4.0 * std::sqrt(4.4 / (4.0 * n)));
  // A different seed is a different specimen; the same seed the same one.
  EXPECT_NE(element_strengths(x, 1, median, weibull(0.0, 2))[7], s[7]);
  EXPECT_EQ(element_strengths(x, 1, median, weibull(0.0, 1))[7], s[7]);
}

TEST(StrengthField, CorrelatedFieldIsStandardNormalWithItsCorrelationLength) {
  const double lc = 1.0;
  for (int dims : {2, 3}) {
    // Pairs (x, x + r e) at points 4 lc apart (independent of each other).
    const int side = dims == 3 ? 14 : 60, nk = dims == 3 ? side : 1;
    const Vec3 lo{0, 0, 0}, hi{4.0 * side + 2, 4.0 * side + 2, dims == 3 ? 4.0 * side + 2 : 0};
    const CorrelatedNormalField field(dims, lc, 7, lo, hi);
    for (double r : {0.5, 1.0, 1.5}) {
      double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
      int n = 0;
      for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
          for (int k = 0; k < nk; ++k) {
            const Vec3 a{4.0 * i + 0.3, 4.0 * j + 0.1, dims == 3 ? 4.0 * k + 0.2 : 0.0};
            const Vec3 b{a[0] + r * 0.6, a[1] + r * 0.8, a[2]};
            const double za = field.at(a), zb = field.at(b);
            sa += za, sb += zb, saa += za * za, sbb += zb * zb, sab += za * zb, ++n;
          }
      const double var_a = saa / n - (sa / n) * (sa / n);
      const double rho =
          (sab / n - sa / n * sb / n) / std::sqrt(var_a * (sbb / n - sb / n * sb / n));
      const double expected = std::exp(-r * r / (lc * lc));
      // Standard errors: variance sqrt(2 / n), correlation (1 - rho^2) / sqrt(n).
      EXPECT_NEAR(var_a, 1.0, 4.0 * std::sqrt(2.0 / n)) << dims << "d";
      EXPECT_NEAR(rho, expected, 4.0 * (1 - expected * expected) / std::sqrt(n) + 0.01)
          << dims << "d, r = " << r;
    }
  }
}

TEST(StrengthField, SameFieldForAnyThreadCountAndAnyBox) {
  std::vector<Vec3> x(5000);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = {1e-5 * (i % 97), 1e-5 * (i / 97), 3e-6 * (i % 7)};
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = element_strengths(x, 3, median, weibull(0.1e-3));
  omp_set_num_threads(2);
  const auto two = element_strengths(x, 3, median, weibull(0.1e-3));
  omp_set_num_threads(threads);
  EXPECT_EQ(one, two);
  // A point's value does not depend on the box the lattice was cached for.
  const CorrelatedNormalField small(3, 0.1e-3, 1, x[100], x[100]);
  const CorrelatedNormalField large(3, 0.1e-3, 1, {-1e-3, -1e-3, -1e-3}, {2e-3, 2e-3, 2e-3});
  EXPECT_EQ(small.at(x[100]), large.at(x[100]));
}

TEST(StrengthField, EachElementDamagesAtItsOwnThreshold) {
  // A bar under uniform tension 18 MPa (about the median): one step of dt gives each element D = dt
  // rate(25 MPa, sigma_star_e) away from its free ends, with a local and a nonlocal (the average of
  // a uniform stress is uniform) law.
  for (auto reg : {Regularization::local, Regularization::nonlocal}) {
    SolidOptions o;
    o.damage.regularization.type = reg;
    o.damage.regularization.update_interval = 1e-15; // one pass per window
    o.damage.scatter = {StrengthDistribution::weibull, 4.0, 0.0, 3};
    o.body.length = 40 * 0.1e-3;
    o.h = 0.1e-3;
    SolidModel m(o, Geometry::one_d);
    ASSERT_EQ(m.strengths().size(), m.elements());
    const double sigma = 18e6, modulus_p = m.material().lambda0() + 2 * m.material().mu0();
    std::vector<double> u(m.nodes());
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = sigma / modulus_p * 0.1e-3 * double(i);
    m.set_displacement(u);
    const double dt = 1e-3 * m.stable_dt();
    m.step(dt);
    if (reg == Regularization::nonlocal) m.step(dt); // the window's damage lands one pass later
    int below = 0, above = 0;
    for (std::size_t e = 1; e + 1 < m.elements(); ++e) { // the ends unload within the step
      const double own = m.strengths()[e];
      const double expected = own < sigma ? dt * m.material().damage.rate(sigma, own) : 0.0;
      EXPECT_NEAR(m.states()[e].D, expected, 1e-6 * expected + 1e-300) << e;
      (own < sigma ? below : above)++;
    }
    EXPECT_GT(below, 5); // the modulus-4 sample straddles 18 MPa
    EXPECT_GT(above, 5);
  }
}
