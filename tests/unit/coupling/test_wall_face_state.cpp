// The second-order embedded wall's states on the edge line (physics.md 3.2): the crossing state
// and the face state are exact for data linear along the edge, the crossing state is limited at
// an extremum, and a resting wall in resting fluid still gives exactly the pressure flux.
#include "coupling/fluid_solid_riemann.hpp"

#include <gtest/gtest.h>
#include <limits>

namespace shockfrac::coupling {
namespace {

const StiffenedGas water{};

// A state linear in s (cell widths along e_face from x_i).
fluid::Primitive linear(double s) {
  return {1000.0 + 2.0 * s, 1.0 - 0.5 * s, 0.25 * s, 0.0, 1e5 + 3e3 * s};
}

CrossedFace face_at(double theta) {
  CrossedFace f;
  f.n_wall = {-1.0, 0.0, 0.0}; // out of the solid, which lies along +x
  f.theta = theta;
  f.e_face = {1.0, 0.0, 0.0};
  f.behind = linear(-1.0);
  f.two_behind = linear(-2.0);
  return f;
}

void expect_state(const fluid::Primitive& a, const fluid::Primitive& b) {
  EXPECT_NEAR(a.rho, b.rho, 1e-9);
  EXPECT_NEAR(a.u, b.u, 1e-12);
  EXPECT_NEAR(a.v, b.v, 1e-12);
  EXPECT_NEAR(a.w, b.w, 1e-12);
  EXPECT_NEAR(a.p, b.p, 1e-6);
}

TEST(WallFaceState, ExactForLinearDataAlongTheEdge) {
  for (double theta : {0.05, 0.3, 0.5, 0.9}) {
    const CrossedFace f = face_at(theta);
    expect_state(crossing_state(linear(0.0), f, water), linear(theta));
    // W* stands in for the state at x_G; the face x_i + h/2 then reads the line at 1/2.
    expect_state(face_state(linear(0.0), linear(theta), f), linear(0.5));
  }
}

TEST(WallFaceState, WithoutCellsBehindTheFormerForm) {
  CrossedFace f = face_at(0.1);
  f.two_behind.reset();
  expect_state(crossing_state(linear(0.0), f, water), linear(0.0));
  f.behind.reset();
  // W_i + (W* - W_i) / (2 max(theta, theta_min)): theta_min = 0.25 doubles the difference.
  expect_state(face_state(linear(0.0), linear(1.0), f), linear(2.0));
}

TEST(WallFaceState, CrossingStateNotExtrapolatedAtAnExtremum) {
  CrossedFace f = face_at(0.4);
  f.behind = linear(1.0); // W_i - W_k and W_k - W_k2 of opposite signs
  expect_state(crossing_state(linear(0.0), f, water), linear(0.0));
}

TEST(WallFaceState, RestingWallInRestingFluidGivesThePressureFlux) {
  const fluid::Primitive rest{1000.0, 0.0, 0.0, 0.0, 1e5};
  CrossedFace f = face_at(0.2);
  f.behind = f.two_behind = rest;
  const fluid::Conserved F = interface_flux(rest, f, InterfaceOrder::second, water,
                                            -std::numeric_limits<double>::infinity());
  EXPECT_EQ(F.rho, 0.0);
  EXPECT_EQ(F.mx, 1e5);
  EXPECT_EQ(F.my, 0.0);
  EXPECT_EQ(F.E, 0.0);
}

} // namespace
} // namespace shockfrac::coupling
