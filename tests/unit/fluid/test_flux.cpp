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
    for (const Primitive& q : states) expect_flux_near(numerical_flux(s, q, q, water), physical_flux(q, water), 1e-12);
}

TEST(Flux, SupersonicUpwinding) {
  const StiffenedGas air{1.4, 0.0};
  const Primitive l{1, 3, 0.1, 0, 1}, r{0.5, 2.5, 0.2, 0, 0.8};  // both supersonic to the right
  for (FluxScheme s : schemes) expect_flux_near(numerical_flux(s, l, r, air), physical_flux(l, air), 1e-12);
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
  for (Limiter l : {Limiter::minmod, Limiter::van_leer, Limiter::mc}) {
    EXPECT_EQ(limited_slope(l, 1, -1), 0.0);
    EXPECT_EQ(limited_slope(l, 0, 2), 0.0);
    EXPECT_DOUBLE_EQ(limited_slope(l, 2, 2), 2.0);  // linear data reconstructed exactly
  }
}
