// Numerical fluxes: consistency, upwinding, stationary contacts, rotation into the face frame,
// agreement with the exact Godunov flux for weak waves; limiters.
#include "fluid/flux.hpp"
#include "fluid/interface_fluxes.hpp"
#include "fluid/reconstruction.hpp"

#include <gtest/gtest.h>

using namespace shockfrac::fluid;

namespace {
const StiffenedGas water{6.12, 343e6};
const FluxScheme schemes[] = {FluxScheme::hllc, FluxScheme::exact, FluxScheme::roe};

void expect_flux_near(const Conserved& a, const Conserved& b, double rel) {
  const double s = 1.0 + std::abs(b.rho) * 1500 + std::abs(b.mx) + std::abs(b.E) / 1500;
  EXPECT_NEAR(a.rho, b.rho, rel * s / 1500);
  EXPECT_NEAR(a.mx, b.mx, rel * s);
  EXPECT_NEAR(a.my, b.my, rel * s);
  EXPECT_NEAR(a.mz, b.mz, rel * s);
  EXPECT_NEAR(a.E, b.E, rel * s * 1500);
}
} // namespace

TEST(Flux, ConsistentWithPhysicalFlux) {
  const Primitive states[] = {{1000, 0, 0, 0, 1e5}, {1010, 12, -3, 4, 2e7}, {990, -30, 5, 1, -4e6}};
  for (FluxScheme s : schemes)
    for (const Primitive& q : states)
      expect_flux_near(numerical_flux(s, q, q, water), physical_flux(q, water), 1e-12);
}

TEST(Flux, SupersonicUpwinding) {
  const StiffenedGas air{1.4, 0.0};
  const Primitive l{1, 3, 0.1, 0, 1}, r{0.5, 2.5, 0.2, 0, 0.8}; // both supersonic to the right
  for (FluxScheme s : schemes)
    expect_flux_near(numerical_flux(s, l, r, air), physical_flux(l, air), 1e-12);
}

TEST(Flux, StationaryContactIsExact) {
  const Primitive l{1000, 0, 2, -1, 3e6}, r{800, 0, -4, 0.5, 3e6};
  for (FluxScheme s : {FluxScheme::hllc, FluxScheme::exact}) {
    const Conserved f = numerical_flux(s, l, r, water);
    EXPECT_NEAR(f.rho, 0.0, 1e-9);
    EXPECT_NEAR(f.mx, 3e6, 1e-6);
    EXPECT_NEAR(f.my, 0.0, 1e-9);
    EXPECT_NEAR(f.E, 0.0, 1e-3);
  }
}

TEST(Flux, WeakWavesAgreeWithExactGodunov) {
  const Primitive l{1001, 1.0, 0.5, 0, 1.2e6}, r{1000, -0.5, 0.2, 0, 1e5};
  const Conserved e = exact_flux(l, r, water);
  expect_flux_near(hllc_flux(l, r, water), e, 2e-3);
  expect_flux_near(roe_flux(l, r, water), e, 2e-3);
}

TEST(Flux, FaceFrameAxesAreCyclic) {
  // Face frame of axis a: (normal, t1, t2) = components (a, a+1, a+2) mod 3.
  const Conserved f{1, 2, 3, 4, 5};
  const Conserved y = from_face_frame(f, 1), z = from_face_frame(f, 2);
  EXPECT_EQ(y.my, 2);
  EXPECT_EQ(y.mz, 3);
  EXPECT_EQ(y.mx, 4);
  EXPECT_EQ(z.mz, 2);
  EXPECT_EQ(z.mx, 3);
  EXPECT_EQ(z.my, 4);
}

TEST(Limiter, Values) {
  EXPECT_EQ(limited_slope(Limiter::none, 1, 2), 0.0);
  EXPECT_EQ(limited_slope(Limiter::minmod, 1, 2), 1.0);
  EXPECT_EQ(limited_slope(Limiter::minmod, -3, -2), -2.0);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::van_leer, 1, 3), 1.5);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::mc, 1, 3), 2.0);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::mc, 1, 1.5), 1.25);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::superbee, 1, 3), 2.0);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::superbee, 1, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::superbee, -1, -0.25), -0.5);
  for (Limiter l : {Limiter::minmod, Limiter::van_leer, Limiter::mc, Limiter::superbee}) {
    EXPECT_EQ(limited_slope(l, 1, -1), 0.0);
    EXPECT_EQ(limited_slope(l, 0, 2), 0.0);
    EXPECT_DOUBLE_EQ(limited_slope(l, 2, 2), 2.0); // linear data reconstructed exactly
  }
}

// MP5 face value: exact for smooth monotone data (cell averages of a quartic), bounded at a
// step and at an extremum-free jump, mirror-symmetric.
TEST(Reconstruction, Mp5ExactForSmoothDataAndBoundedAtSteps) {
  // Cell averages over [i - 1/2, i + 1/2] of q(x) = x + 0.1 x^2 + 0.01 x^3 + 0.001 x^4
  // (monotone on the stencil); the face value at x = 1/2 is q(1/2).
  auto antiderivative = [](double x) {
    return x * x / 2 + 0.1 * x * x * x / 3 + 0.01 * std::pow(x, 4) / 4 + 0.001 * std::pow(x, 5) / 5;
  };
  auto avg = [&](int i) { return antiderivative(i + 0.5) - antiderivative(i - 0.5); };
  const double q_half = 0.5 + 0.1 * 0.25 + 0.01 * 0.125 + 0.001 * 0.0625;
  EXPECT_NEAR(mp5_face(avg(-2), avg(-1), avg(0), avg(1), avg(2)), q_half, 1e-13);
  // A step: the face value stays between the two cells next to the face.
  for (double up : {1.0, 10.0}) {
    const double v = mp5_face(0.0, 0.0, 0.0, up, up);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, up);
    const double w = mp5_face(0.0, 0.0, up, up, up);
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, up);
  }
  // Uniform data is reproduced; mirrored data gives the mirrored face value.
  EXPECT_DOUBLE_EQ(mp5_face(3.0, 3.0, 3.0, 3.0, 3.0), 3.0);
  EXPECT_NEAR(mp5_face(-avg(2), -avg(1), -avg(0), -avg(-1), -avg(-2)),
              -mp5_face(avg(2), avg(1), avg(0), avg(-1), avg(-2)), 1e-15);
}

// The vector sound speed sqrt(a / rho) (a reciprocal-square-root estimate and two Newton steps
// with AVX-512) agrees with the scalar one to a few ulp over the states of water and gas, and so
// does the vector HLLC flux with the scalar one.
TEST(Flux, VectorSoundSpeedAndHllcMatchScalar) {
  double worst = 0;
  for (double a = 1e3; a < 1e11; a *= 1.37)
    for (double rho = 1e-3; rho < 1e4; rho *= 1.91) {
      simd::vd va = simd::splat(a), vr = simd::splat(rho);
      for (int i = 0; i < simd::lanes; ++i) va[i] *= 1 + 0.1 * i;
      const simd::vd c = simd::sqrt_ratio_(va, vr);
      for (int i = 0; i < simd::lanes; ++i) {
        const double exact = std::sqrt(va[i] / rho);
        worst = std::max(worst, std::abs(c[i] - exact) / exact);
      }
    }
  EXPECT_LT(worst, 4e-16);
  const FaceState<double> l{1100, 12, -3, 4, 1e9}, r{1000, -5, 2, 1, 1e5};
  const FaceFlux<double> s = hllc<double>(l, r, water.gamma, water.p_inf);
  auto lanes = [](const FaceState<double>& f) {
    return FaceState<simd::vd>{simd::splat(f.rho), simd::splat(f.u), simd::splat(f.v),
                               simd::splat(f.w), simd::splat(f.p)};
  };
  const FaceFlux<simd::vd> v = hllc<simd::vd>(lanes(l), lanes(r), water.gamma, water.p_inf);
  EXPECT_NEAR(v.rho[0], s.rho, 1e-14 * std::abs(s.rho));
  EXPECT_NEAR(v.mn[0], s.mn, 1e-14 * std::abs(s.mn));
  EXPECT_NEAR(v.mt1[0], s.mt1, 1e-14 * std::abs(s.mt1));
  EXPECT_NEAR(v.E[0], s.E, 1e-14 * std::abs(s.E));
}
