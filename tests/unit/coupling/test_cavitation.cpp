// The cavitation cut-off on the fluid side of the FIVER interface (physics.md 6.3): the star
// pressure of the one-sided Riemann problem is held at >= p_min (vacuum included), and a
// second-order W_mid below p_min falls back to W*.
#include "core/error.hpp"
#include "coupling/fluid_solid_riemann.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace shockfrac::coupling {
namespace {

const StiffenedGas water{};
constexpr double none = -std::numeric_limits<double>::infinity(); // no floor
constexpr double cutoff = -27e6;                                  // Pa, p_min

} // namespace

TEST(CavitationStar, VacuumThrowsWithoutTheCutoffAndGivesPMinWithIt) {
  EXPECT_THROW(fluid::wall_riemann({1000.0, 0.0, 1e5}, 570.0, water, none), NumericalError);
  const fluid::WallStar s = fluid::wall_riemann({1000.0, 0.0, 1e5}, 570.0, water, cutoff);
  EXPECT_EQ(s.p, -27e6);
  EXPECT_NEAR(s.rho, 1000 * std::pow((343e6 - 27e6) / (343e6 + 1e5), 1 / 6.12), 1e-9);
  // Fluid moving away from a resting wall, too.
  EXPECT_EQ(fluid::wall_riemann({1000.0, -700.0, 1e5}, 0.0, water, cutoff).p, -27e6);
}

TEST(CavitationStar, RarefactionsBelowTheFloorAreHeldAtIt) {
  // +100 m/s: -127.4 MPa (verification.md 1) without the cut-off.
  EXPECT_NEAR(fluid::wall_riemann({1000.0, 0.0, 1e5}, 100.0, water, none).p, -1.27427062e8, 1e2);
  EXPECT_EQ(fluid::wall_riemann({1000.0, 0.0, 1e5}, 100.0, water, cutoff).p, -27e6);
  // Above the floor (and for shocks) nothing changes, bit for bit.
  for (const double uw : {-100.0, -10.0, 0.0, 1.0, 10.0}) {
    const fluid::WallStar a = fluid::wall_riemann({1000.0, 0.0, 1e5}, uw, water, none);
    const fluid::WallStar b = fluid::wall_riemann({1000.0, 0.0, 1e5}, uw, water, cutoff);
    EXPECT_EQ(a.p, b.p) << uw;
    EXPECT_EQ(a.rho, b.rho) << uw;
    EXPECT_EQ(a.wave_speed, b.wave_speed) << uw;
  }
}

TEST(CavitationStar, WallStarAndFluxUseTheFloor) {
  // A wall receding along -x (its outward normal +x, the fluid at x > wall) at 100 m/s: p* is
  // about -143 MPa without the floor.
  const fluid::Primitive w{1000.0, 0.0, 3.0, 0.0, -20e6};
  CrossedFace face;
  face.n_wall = {1.0, 0.0, 0.0};
  face.u_wall = -100.0;
  face.theta = 0.25; // W_mid = W_i + 2 (W* - W_i): p_mid = 2 p* - p_i
  face.e_face = {-1.0, 0.0, 0.0};
  fluid::WallStar s_none, s_cut;
  const fluid::Primitive star_none = wall_star(w, face, water, none, &s_none);
  const fluid::Primitive star_cut = wall_star(w, face, water, cutoff, &s_cut);
  EXPECT_LT(star_none.p, -27e6);
  EXPECT_EQ(star_cut.p, -27e6);
  EXPECT_EQ(star_cut.u, -100.0); // the wall's normal velocity
  EXPECT_EQ(star_cut.v, 3.0);    // tangential velocity kept
  // Second order: p_mid = -34 MPa < p_min falls back to the first-order flux of W*.
  EXPECT_TRUE(s_cut.floored);
  EXPECT_FALSE(s_none.floored);
  fluid::WallStar s_second;
  const fluid::Conserved second =
      interface_flux(w, face, InterfaceOrder::second, water, cutoff, &s_second);
  EXPECT_TRUE(s_second.floored);
  const fluid::Conserved first = interface_flux(w, face, InterfaceOrder::first, water, cutoff);
  EXPECT_EQ(second.mx, first.mx);
  EXPECT_EQ(second.E, first.E);
  // F(W*) . e_face with e_face = -x, u_n = 100 m/s: rho* u_x u_n + p* e_x.
  EXPECT_NEAR(first.mx, -s_cut.rho * 100.0 * 100.0 + 27e6, 1e-9 * 27e6);
  // Without the floor the extrapolated state is admissible and used: a different flux.
  // Stars above the floor: W_mid = 2 W* - W_i (theta clamped) falls below it only for the
  // faster wall (p* about -21.6 MPa, p_mid about -33 MPa; at 5 m/s -17.2 and -24.4 MPa).
  const fluid::Primitive near{1000.0, 0.0, 0.0, 0.0, -10e6};
  for (const double receding : {5.0, 8.0}) {
    CrossedFace slow = face;
    slow.u_wall = -receding;
    slow.theta = 0.1; // clamped to theta_min: k = 2
    fluid::WallStar st;
    const fluid::Conserved f2 =
        interface_flux(near, slow, InterfaceOrder::second, water, cutoff, &st);
    const fluid::Conserved f1 = interface_flux(near, slow, InterfaceOrder::first, water, cutoff);
    EXPECT_GT(st.p, -27e6) << receding;
    EXPECT_EQ(st.floored, receding == 8.0) << receding;
    EXPECT_EQ(f2.E == f1.E, receding == 8.0) << receding;
  }
  EXPECT_NE(interface_flux(w, face, InterfaceOrder::second, water, none).mx,
            interface_flux(w, face, InterfaceOrder::first, water, none).mx);
}

} // namespace shockfrac::coupling
