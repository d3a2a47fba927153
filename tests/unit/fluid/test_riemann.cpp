// Exact stiffened-gas Riemann solver and the one-sided wall problem against published values
// (Toro's tests, verification.md sections 1-2), mirror symmetry and one-sided == two-sided.
#include "core/error.hpp"
#include "fluid/exact_riemann.hpp"
#include "fluid/wall_riemann.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::fluid;

namespace {

const StiffenedGas ideal{1.4, 0.0};
const StiffenedGas water{6.12, 343e6};

void expect_rel(double value, double expected, double tol, const char* what) {
  EXPECT_NEAR(value, expected, tol * std::abs(expected)) << what;
}

struct Case {
  const char* name;
  State1D l, r;
  StiffenedGas el, er;
  double p_star, u_star;
};

} // namespace

TEST(ExactRiemann, ToroAndWaterTable) {
  const Case cases[] = {
      {"Toro 1 (Sod)", {1, 0, 1}, {0.125, 0, 0.1}, ideal, ideal, 0.30313, 0.927453},
      {"Toro 3", {1, 0, 1000}, {1, 0, 0.01}, ideal, ideal, 460.894, 19.5975},
      {"Toro 4 (book; verification.md 'Toro 5')",
       {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, ideal, ideal, 1691.64, 8.68975},
      {"water 100 MPa", {1000, 0, 1e8}, {1000, 0, 1e5}, water, water, 4.8728941e7, 32.255628},
      {"water 1 GPa", {1000, 0, 1e9}, {1000, 0, 1e5}, water, water, 4.3605894e8, 228.13554},
      {"water 1 GPa dense", {1100, 0, 1e9}, {1000, 0, 1e5}, water, water, 4.238954e8, 223.0971},
      {"water/air", {1000, 0, 1e9}, {50, 0, 1e5}, {4.4, 6e8}, ideal, 1.4190477e7, 482.61041},
  };
  for (const Case& c : cases) {
    const RiemannSolution s = solve_riemann(c.l, c.r, c.el, c.er);
    expect_rel(s.p_star, c.p_star, 1e-5, c.name);
    expect_rel(s.u_star, c.u_star, 1e-5, c.name);
  }
  // The table's rounding of Toro 4 (1691.65, 8.68977) is within 1e-5 too.
  const RiemannSolution t4 = solve_riemann({5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, ideal);
  expect_rel(t4.p_star, 1691.65, 1e-5, "Toro 4 table");
  expect_rel(t4.u_star, 8.68977, 1e-5, "Toro 4 table");
}

TEST(ExactRiemann, Toro2SymmetricRarefactionsAndToro5Galilean) {
  const RiemannSolution t2 = solve_riemann({1, -2, 0.4}, {1, 2, 0.4}, ideal);
  expect_rel(t2.p_star, 0.00189387, 1e-5, "Toro 2");
  EXPECT_NEAR(t2.u_star, 0.0, 1e-12);
  EXPECT_FALSE(t2.left_shock);
  EXPECT_FALSE(t2.right_shock);
  // Toro 5 is Toro 3 seen from a frame moving at -19.59745: same p*, u* shifted.
  const RiemannSolution t3 = solve_riemann({1, 0, 1000}, {1, 0, 0.01}, ideal);
  const RiemannSolution t5 = solve_riemann({1, -19.59745, 1000}, {1, -19.59745, 0.01}, ideal);
  expect_rel(t5.p_star, 460.894, 1e-5, "Toro 5");
  EXPECT_NEAR(t5.u_star, t3.u_star - 19.59745, 1e-9);
}

TEST(ExactRiemann, WaterStarDensitiesAndTension) {
  const RiemannSolution s = solve_riemann({1000, 0, 1e8}, {1000, 0, 1e5}, water);
  expect_rel(s.rho_star_left, 980.10264, 1e-7, "left star density");
  expect_rel(s.rho_star_right, 1021.8630, 1e-7, "right star density");
  const RiemannSolution t = solve_riemann({1000, -50, 1e5}, {1000, 50, 1e5}, water);
  expect_rel(t.p_star, -6.7954842e7, 1e-5, "tension");
  EXPECT_NEAR(t.u_star, 0.0, 1e-9);
}

TEST(ExactRiemann, MirrorSymmetry) {
  const Case cases[] = {
      {"sod", {1, 0.3, 1}, {0.125, -0.2, 0.1}, ideal, ideal, 0, 0},
      {"water/air", {1000, 10, 1e9}, {50, -5, 1e5}, {4.4, 6e8}, ideal, 0, 0},
      {"water tension", {1000, -40, 2e5}, {1010, 60, 1e5}, water, water, 0, 0},
  };
  for (const Case& c : cases) {
    const RiemannSolution s = solve_riemann(c.l, c.r, c.el, c.er);
    const RiemannSolution m = solve_riemann({c.r.rho, -c.r.u, c.r.p}, {c.l.rho, -c.l.u, c.l.p}, c.er, c.el);
    expect_rel(m.p_star, s.p_star, 1e-13, c.name);
    EXPECT_NEAR(m.u_star, -s.u_star, 1e-13 * (std::abs(s.u_star) + 1.0)) << c.name;
    for (double xi : {-3000.0, -1500.0, -700.0, -1.0, 0.5, 300.0, 1200.0, 2500.0}) {
      const State1D a = sample(s, xi).state;
      const State1D b = sample(m, -xi).state;
      expect_rel(b.rho, a.rho, 1e-12, c.name);
      expect_rel(b.p + 1.0, a.p + 1.0, 1e-12, c.name);
      EXPECT_NEAR(b.u, -a.u, 1e-12 * (std::abs(a.u) + 1.0)) << c.name << " xi " << xi;
    }
  }
}

TEST(ExactRiemann, SamplingIsContinuousThroughRarefaction) {
  const RiemannSolution s = solve_riemann({1000, 0, 1e5}, {1000, 300, 1e5}, water);
  const WaveSpeeds w = wave_speeds(s);
  const State1D head = sample(s, w.left_head + 1e-9).state;
  const State1D tail = sample(s, w.left_tail - 1e-9).state;
  expect_rel(head.p + water.p_inf, 1e5 + water.p_inf, 1e-9, "fan head");
  expect_rel(tail.p + water.p_inf, s.p_star + water.p_inf, 1e-9, "fan tail");
  EXPECT_NEAR(tail.u, s.u_star, 1e-6);
}

TEST(ExactRiemann, VacuumIsReported) {
  EXPECT_THROW(solve_riemann({1000, -800, 1e5}, {1000, 800, 1e5}, water), NumericalError);
  EXPECT_THROW(solve_riemann({1, -10, 0.4}, {1, 10, 0.4}, ideal), NumericalError);
}

TEST(WallRiemann, VerificationTable) {
  struct Row {
    double uw, p, rho, speed;
  };
  const Row rows[] = {{-100, 1.63895068e8, 1065.02159, -1637.951},
                      {-10, 1.47696833e7, 1006.86357, -1466.968},
                      {-1, 1.55084010e6, 1000.68973, -1450.840},
                      {1, -1.34727941e6, 999.309525, 0},
                      {10, -1.42130006e7, 993.061467, 0},
                      {100, -1.27427062e8, 926.876386, 0},
                      {500, -3.40982315e8, 432.044239, 0}};
  for (const Row& r : rows) {
    const WallStar w = wall_riemann({1000, 0, 1e5}, r.uw, water);
    expect_rel(w.p, r.p, 1e-8, "p*");
    expect_rel(w.rho, r.rho, 1e-8, "rho*");
    EXPECT_EQ(w.shock, r.uw < 0);
    if (w.shock) expect_rel(w.wave_speed, r.speed, 1e-6, "shock speed");
  }
  EXPECT_THROW(wall_riemann({1000, 0, 1e5}, 566.1, water), NumericalError);
  EXPECT_NO_THROW(wall_riemann({1000, 0, 1e5}, 566.0, water));
}

TEST(WallRiemann, RestingWallGivesExactlyThePressure) {
  const WallStar w = wall_riemann({998.7, 0, 123456.789}, 0.0, water);
  EXPECT_EQ(w.p, 123456.789);
  EXPECT_EQ(w.rho, 998.7);
}

TEST(WallRiemann, EqualsTwoSidedMirrorProblem) {
  const State1D states[] = {{1000, 0, 1e5}, {1020, 13.6, 2e7}, {990, -8, -5e6}, {1100, 200, 1e9}};
  for (const State1D& s : states)
    for (double uw : {-150.0, -10.0, -0.3, 0.0, 0.4, 9.0, 120.0}) {
      const WallStar w = wall_riemann(s, uw, water);
      const RiemannSolution two = solve_riemann(s, {s.rho, 2 * uw - s.u, s.p}, water);
      EXPECT_NEAR(w.p, two.p_star, 1e-10 * (std::abs(two.p_star) + water.p_inf)) << s.u << " " << uw;
      EXPECT_NEAR(two.u_star, uw, 1e-10 * (std::abs(uw) + 1.0));
      expect_rel(w.rho, two.rho_star_left, 1e-10, "rho*");
      EXPECT_EQ(w.shock, two.left_shock);
    }
}
