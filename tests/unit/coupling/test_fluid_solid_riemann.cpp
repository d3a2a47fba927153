// One-sided Riemann problem and FIVER face flux: closed-form values (verification.md 1), the
// mirror-state equivalence with a two-sided exact solver, and the rest-state pressure flux.
#include "core/error.hpp"
#include "coupling/fluid_solid_riemann.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>

namespace shockfrac::coupling {
namespace {

const StiffenedGas water{};
constexpr double no_floor = -std::numeric_limits<double>::infinity();

// Independent two-sided exact solver (Toro's pressure functions with p -> p + p_inf), symmetric
// data only needs the star pressure and the left star density.
struct TwoSided {
  double p = 0, u = 0, rho_l = 0;
};
double f_k(double p, double rho, double pk, const StiffenedGas& g, double& df) {
  const double pb = pk + g.p_inf, ps = p + g.p_inf;
  const double c = std::sqrt(g.gamma * pb / rho);
  if (p > pk) {
    const double A = 2.0 / ((g.gamma + 1.0) * rho), B = (g.gamma - 1.0) / (g.gamma + 1.0) * pb;
    const double q = std::sqrt(A / (ps + B));
    df = q * (1.0 - 0.5 * (p - pk) / (ps + B));
    return (p - pk) * q;
  }
  const double e = (g.gamma - 1.0) / (2.0 * g.gamma);
  df = 1.0 / (rho * c) * std::pow(ps / pb, -(g.gamma + 1.0) / (2.0 * g.gamma));
  return 2.0 * c / (g.gamma - 1.0) * (std::pow(ps / pb, e) - 1.0);
}
TwoSided two_sided(double rl, double ul, double pl, double rr, double ur, double pr,
                   const StiffenedGas& g) {
  double p = 0.5 * (pl + pr);
  for (int it = 0; it < 200; ++it) {
    double dl, dr;
    const double F = f_k(p, rl, pl, g, dl) + f_k(p, rr, pr, g, dr) + (ur - ul);
    double step = F / (dl + dr);
    double pn = p - step;
    while (pn + g.p_inf <= 0) pn = 0.5 * (p - g.p_inf) + 0.5 * p, pn = 0.5 * (pn + p);
    if (std::abs(pn - p) <= 1e-15 * (std::abs(p) + g.p_inf)) {
      p = pn;
      break;
    }
    p = pn;
  }
  double dl, dr;
  TwoSided s;
  s.p = p;
  s.u = 0.5 * (ul + ur) + 0.5 * (f_k(p, rr, pr, g, dr) - f_k(p, rl, pl, g, dl));
  const double ratio = (p + g.p_inf) / (pl + g.p_inf);
  const double m = (g.gamma - 1.0) / (g.gamma + 1.0);
  s.rho_l = p > pl ? rl * (ratio + m) / (m * ratio + 1.0) : rl * std::pow(ratio, 1.0 / g.gamma);
  return s;
}

TEST(WallRiemann, VerificationTable) {
  struct Row {
    double uw, p, rho;
  };
  // Water at rest; the table's u_w is the wall velocity with positive = away from the fluid... the
  // table's negative u_w pushes into the fluid, i.e. u_w along the fluid->wall normal is -u_w.
  const Row rows[] = {{-100, 1.63895068e8, 1065.02159}, {-10, 1.47696833e7, 1006.86357},
                      {-1, 1.55084010e6, 1000.68973},   {1, -1.34727941e6, 999.309525},
                      {10, -1.42130006e7, 993.061467},  {100, -1.27427062e8, 926.876386},
                      {500, -3.40982315e8, 432.044239}};
  for (const Row& r : rows) {
    const fluid::WallStar s = fluid::wall_riemann({1000.0, 0.0, 1e5}, r.uw, water, no_floor);
    EXPECT_NEAR(s.p, r.p, 1e-7 * std::abs(r.p)) << r.uw;
    EXPECT_NEAR(s.rho, r.rho, 1e-7 * r.rho) << r.uw;
    EXPECT_EQ(s.shock, r.uw < 0) << r.uw;
  }
  EXPECT_NEAR(fluid::wall_riemann({1000.0, 0.0, 1e5}, -10, water, no_floor).wave_speed, -1466.968,
              1e-3);
  EXPECT_THROW(fluid::wall_riemann({1000.0, 0.0, 1e5}, 570.0, water, no_floor), NumericalError);
}

TEST(WallRiemann, EqualsMirrorTwoSidedProblem) {
  // Both branches, strong and weak, moving fluid and moving walls.
  const double cases[][4] = {{1000, 0, 1e5, -300},  {1000, 0, 1e5, -1},  {1000, 50, 2e7, 10},
                             {1000, 13.57, 2e7, 0}, {1000, 0, 1e5, 1},   {1000, -20, 5e6, 150},
                             {1100, 5, 1e9, -40},   {1000, 0, -5e6, 2.5}};
  for (const auto& c : cases) {
    const double rho = c[0], u = c[1], p = c[2], uw = c[3];
    const fluid::WallStar s = fluid::wall_riemann({rho, u, p}, uw, water, no_floor);
    const TwoSided t = two_sided(rho, u, p, rho, 2 * uw - u, p, water);
    EXPECT_NEAR(s.p, t.p, 1e-10 * (std::abs(t.p) + water.p_inf)) << u << " " << uw;
    EXPECT_NEAR(s.rho, t.rho_l, 1e-10 * rho) << u << " " << uw;
    EXPECT_NEAR(t.u, uw, 1e-10 * (1 + std::abs(uw)));
  }
}

TEST(InterfaceFlux, RestGivesExactPressureFlux) {
  const fluid::Primitive w{998.7, 0, 0, 0, 3.3e5};
  for (auto order : {InterfaceOrder::first, InterfaceOrder::second}) {
    CrossedFace f;
    f.n_wall = {-0.6, 0.8, 0.0};
    f.e_face = {0, 1, 0};
    f.theta = 0.13;
    const fluid::Conserved F = interface_flux(w, f, order, water, no_floor);
    EXPECT_EQ(F.rho, 0.0);
    EXPECT_EQ(F.mx, 0.0);
    EXPECT_EQ(F.my, w.p);
    EXPECT_EQ(F.mz, 0.0);
    EXPECT_EQ(F.E, 0.0);
  }
}

TEST(InterfaceFlux, StarKeepsTangentialVelocityAndWallNormalVelocity) {
  const fluid::Primitive w{1000, 3.0, 4.0, -1.0, 1e6};
  CrossedFace f;
  f.n_wall = {-1, 0, 0}; // wall on the +x side of the fluid
  f.u_wall = -2.0;       // moving in +x, i.e. away from the fluid... along n_wall: -2
  f.e_face = {1, 0, 0};
  const fluid::Primitive s = wall_star(w, f, water, no_floor);
  EXPECT_NEAR(s.u, 2.0, 1e-14);
  EXPECT_EQ(s.v, 4.0);
  EXPECT_EQ(s.w, -1.0);
  EXPECT_GT(s.p, w.p); // fluid at 3 m/s catches a wall receding at 2 m/s: compression
  const fluid::Conserved F = interface_flux(w, f, InterfaceOrder::first, water, no_floor);
  EXPECT_NEAR(F.rho, s.rho * 2.0, 1e-9);
}

// docs/model.md 7.2.2, "Corners": a face oblique to the wall (n . e = 0.5) whose fluid moves into
// it along e but away from the wall along n gets p* = p (u_L = u_w); where the two agree, the
// usual star; over every direction of the fluid's velocity, and a moving wall, the face's
// pressure never does negative work on the fluid relative to the wall: (p* - p)(u_e - u_w n.e) >=
// 0.
TEST(InterfaceFlux, ObliqueFaceNeverPullsTheFluidIn) {
  const double a = std::acos(0.5); // n = (cos a, sin a, 0), e = +x
  CrossedFace f;
  f.n_wall = {-std::cos(a), -std::sin(a), 0.0};
  f.e_face = {1.0, 0.0, 0.0};
  const fluid::Primitive away{1000.0, 10.0, -30.0, 0.0, 1e6}; // V . e = 10, V . n = -21
  const fluid::Primitive s = wall_star(away, f, water, no_floor);
  EXPECT_EQ(riemann_normal_velocity(away, f), 0.0);
  EXPECT_EQ(s.p, away.p);
  EXPECT_NEAR(s.u * std::cos(a) + s.v * std::sin(a), 0.0, 1e-12); // the wall's normal velocity
  const fluid::Primitive into{1000.0, 10.0, 10.0, 0.0, 1e6};      // V . e = 10, V . n = 13.66
  const double u_n = 10.0 * std::cos(a) + 10.0 * std::sin(a);
  EXPECT_EQ(riemann_normal_velocity(into, f), u_n);
  EXPECT_EQ(wall_star(into, f, water, no_floor).p,
            fluid::wall_riemann({1000.0, u_n, 1e6}, 0.0, water, no_floor).p);
  for (double u_wall : {0.0, 3.0, -7.0}) {
    f.u_wall = u_wall;
    const double u_w = -u_wall, n_e = std::cos(a);
    int pushed = 0;
    for (int k = 0; k < 360; ++k) {
      const double phi = 2 * std::numbers::pi * (k + 0.5) / 360;
      const fluid::Primitive q{1000.0, 25.0 * std::cos(phi), 25.0 * std::sin(phi), 4.0, 1e6};
      const double work = (wall_star(q, f, water, no_floor).p - q.p) * (q.u - u_w * n_e);
      EXPECT_GE(work, 0.0) << phi << " " << u_wall;
      pushed += work > 0.0;
    }
    EXPECT_GT(pushed, 90); // the usual star where n and e agree (about a third of the circle)
  }
  // Along the grid's axes (n = e) the star of u_L = V . n always.
  CrossedFace aligned;
  aligned.n_wall = {-1.0, 0.0, 0.0};
  aligned.e_face = {1.0, 0.0, 0.0};
  aligned.u_wall = -2.0;
  for (double u : {-5.0, 1.0, 2.0, 3.0})
    EXPECT_EQ(riemann_normal_velocity({1000.0, u, 7.0, 0.0, 1e6}, aligned), u);
}

// docs/model.md 7.2.2, "Corners": a corner face carries the wall's motion and nothing else,
// W* . e = u_w n . e, for both orders, with the same p* as the face of a plain cell; the wall's
// normal velocity and the velocity's part along neither n nor e are kept.
TEST(InterfaceFlux, CornerFaceCarriesOnlyTheWallsMotion) {
  CrossedFace f;
  const double a = 0.4;
  f.n_wall = {-std::cos(a), -std::sin(a), 0.0};
  f.e_face = {1.0, 0.0, 0.0};
  f.theta = 0.6;
  const fluid::Primitive q{1000.0, 12.0, -30.0, 5.0, 2e6};
  for (double u_wall : {0.0, 3.0, -7.0}) {
    f.u_wall = u_wall;
    const double u_w = -u_wall, n_e = std::cos(a);
    f.corner = false;
    const fluid::Primitive plain = wall_star(q, f, water, no_floor);
    f.corner = true;
    const fluid::Primitive s = wall_star(q, f, water, no_floor);
    EXPECT_EQ(s.p, plain.p);
    EXPECT_EQ(s.rho, plain.rho);
    EXPECT_NEAR(s.u, u_w * n_e, 1e-12);
    EXPECT_NEAR(s.u * std::cos(a) + s.v * std::sin(a), u_w, 1e-12);
    EXPECT_EQ(s.w, q.w);
    EXPECT_GT(std::abs(plain.u - u_w * n_e), 1.0); // the plain cell's star slips through
    for (auto order : {InterfaceOrder::first, InterfaceOrder::second}) {
      f.behind = fluid::Primitive{1001.0, 10.0, -25.0, 4.0, 2.5e6};
      f.two_behind = fluid::Primitive{1002.0, 8.0, -20.0, 3.0, 3e6};
      const fluid::Conserved F = interface_flux(q, f, order, water, no_floor);
      const double energy =
          water.internal_energy(s.p) + 0.5 * s.rho * (s.u * s.u + s.v * s.v + s.w * s.w) + s.p;
      const fluid::Primitive w = order == InterfaceOrder::first ? q : crossing_state(q, f, water);
      const fluid::Primitive sw = wall_star(w, f, water, no_floor);
      EXPECT_NEAR(F.rho, sw.rho * u_w * n_e, 1e-9);
      EXPECT_NEAR(F.mx, sw.rho * sw.u * u_w * n_e + sw.p, 1e-6);
      EXPECT_NEAR(F.my, sw.rho * sw.v * u_w * n_e, 1e-6);
      if (order == InterfaceOrder::first) {
        EXPECT_NEAR(F.E, energy * u_w * n_e, 1e-3);
      }
      if (u_wall == 0.0) {
        EXPECT_NEAR(F.rho, 0.0, 1e-10); // round-off of rho* 30 m/s
      }
    }
  }
}

} // namespace
} // namespace shockfrac::coupling
