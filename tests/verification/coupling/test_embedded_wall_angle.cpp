// Spatial order of the embedded-boundary flux (physics.md 3.2) against rigid walls at an angle to
// the grid in 2D: a plane acoustic pulse travelling along n = (cos a, sin a) reflects from the
// wall xi = n . x = 0, which cuts the rows and columns at every sub-cell offset. The fluid fills a
// channel |eta| < L (eta = t . x, t = (-sin a, cos a)) closed by that wall; the side walls are
// parallel to the plane wave's flow, so the exact answer is still the incident pulse plus its
// mirror image about xi = 0: p' = f(xi - c0 t) + f(-xi - c0 t). The channel runs out of the grid at
// xi < -6.5 w, where the pulse's tail stays below 1e-7 of its amplitude.
#include "coupling/solver_adapters.hpp"
#include "fluid/fluid_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <optional>
#include <vector>

namespace shockfrac::coupling {
namespace {

constexpr double rho0 = 1000.0, p0 = 1e5, gam = 6.12, p_inf = 343e6;
const double c0 = std::sqrt(gam * (p0 + p_inf) / rho0);
constexpr double a = 1e3, w = 0.3e-3;      // Pa, m: a linear Gaussian pulse
constexpr double xi_c = -2.5 * w;          // its centre at t = 0
constexpr double depth = 6.5 * w;          // of the grid's box along -n from the wall
constexpr double measured_depth = 5.0 * w; // the error is read over -5 w < xi < 0
const double t_end = 2.0 * -xi_c / c0;     // the reflected pulse back at xi_c

double pulse(double xi) {
  return a * std::exp(-(xi - xi_c) * (xi - xi_c) / (w * w));
}

// The wall frame: n along the pulse (into the wall), t along the wall.
struct Frame {
  Vec3 n, t;
  Vec3 point(double xi, double eta) const {
    return {xi * n[0] + eta * t[0], xi * n[1] + eta * t[1], 0.0};
  }
  double xi(const std::array<double, 3>& x) const { return x[0] * n[0] + x[1] * n[1]; }
  double eta(const std::array<double, 3>& x) const { return x[0] * t[0] + x[1] * t[1]; }
};

Frame frame(double degrees) {
  const double r = degrees * std::numbers::pi / 180.0;
  return {{std::cos(r), std::sin(r), 0.0}, {-std::sin(r), std::cos(r), 0.0}};
}

// The solid: a square far larger than the grid (counter-clockwise: normals out of it) with the
// channel cut out (clockwise: normals into the channel). Only the channel's walls cross the grid.
Surface channel_walls(const Frame& f, double L) {
  Surface s;
  s.geometry = Geometry::two_d;
  const double big = 100 * w, far = -30 * w;
  s.x = {{-big, -big, 0}, {big, -big, 0},   {big, big, 0},   {-big, big, 0},
         f.point(0, -L),  f.point(far, -L), f.point(far, L), f.point(0, L)};
  s.v.assign(s.x.size(), Vec3{});
  s.faces = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0},
             {4, 5, 0}, {5, 6, 0}, {6, 7, 0}, {7, 4, 0}};
  return s;
}

struct Channel {
  double degrees = 25.0;
  double half_width = 1.5 * w;       // L
  double strip = 1.5 * w;            // the error is read over |eta| < strip
  std::array<double, 2> shift{0, 0}; // of the grid, in cells (walls inside cells at 0 degrees)
  // The grid's corner on a multiple of the coarsest cell (w/4) before the shift: the end wall then
  // cuts every level's cells alike (at 45 degrees every crossing at one theta).
  bool snap = false;
};

// What a run gives: the mean error over all read cells and over those more than w/2 from every
// wall, and the displacement along n of the reflected pulse's centroid (m).
struct ChannelError {
  double all = 0.0, away = 0.0, pulse_shift = 0.0;
};

// Mean |p' - exact| over a, over the active cells of the strip with -5 w < xi < 0, on a grid of
// cell size h covering -depth < xi < w/2, |eta| < L + w/2.
ChannelError channel_error(const Channel& ch, double h, InterfaceOrder order) {
  const Frame f = frame(ch.degrees);
  std::array<double, 2> lo{1.0, 1.0}, hi{-1.0, -1.0};
  for (double xi : {-depth, 0.5 * w})
    for (double eta : {-ch.half_width - 0.5 * w, ch.half_width + 0.5 * w}) {
      const Vec3 x = f.point(xi, eta);
      for (int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
    }
  fluid::FluidOptions fo;
  fo.geometry = Geometry::two_d;
  fo.grid.h = h;
  for (int d = 0; d < 2; ++d) {
    if (ch.snap) lo[d] = std::floor(lo[d] / (0.25 * w)) * 0.25 * w;
    lo[d] -= ch.shift[d] * h;
  }
  fo.grid.min = {lo[0], lo[1]};
  fo.grid.max = {lo[0] + std::ceil((hi[0] - lo[0]) / h) * h,
                 lo[1] + std::ceil((hi[1] - lo[1]) / h) * h};
  fo.initial.type = fluid::InitialType::ambient;
  fo.scheme.limiter = fluid::Limiter::mp5;
  fluid::FluidSolver fluid(fo, std::nullopt);
  fluid.set_state([&](const std::array<double, 3>& x) {
    const double xi = f.xi(x), in = pulse(xi), out = pulse(-xi), un = (in - out) / (rho0 * c0);
    return fluid::Primitive{rho0 + (in + out) / (c0 * c0), un * f.n[0], un * f.n[1], 0,
                            p0 + in + out};
  });
  Intersector walls(make_lattice(fluid.grid()), 0.25, 1); // no gap closing in the corners
  walls.search(channel_walls(f, ch.half_width));
  fluid.set_active(walls.active());
  FiverFluxes fluxes(walls, order);
  while (fluid.time() < t_end * (1 - 1e-14))
    fluid.advance(std::min(fluid.stable_dt(), t_end - fluid.time()), &fluxes);
  double err = 0.0, err_away = 0.0;
  int read = 0, read_away = 0;
  // First moments along xi of the reflected pulse, computed (minus the incident part) and exact.
  double m0 = 0.0, m1 = 0.0, x0 = 0.0, x1 = 0.0;
  const fluid::IndexBox b = fluid.grid().interior();
  for (int j = b.lo[1]; j < b.hi[1]; ++j)
    for (int i = b.lo[0]; i < b.hi[0]; ++i) {
      const std::size_t c = fluid.grid().index(i, j, 0);
      const auto x = fluid.grid().centre(c);
      const double xi = f.xi(x);
      if (!fluid.active()[c] || xi < -measured_depth || std::abs(f.eta(x)) > ch.strip) continue;
      const double reflected = fluid.cell_state(c).p - p0 - pulse(xi - c0 * t_end);
      const double exact = pulse(-xi - c0 * t_end), e = std::abs(reflected - exact);
      err += e, ++read;
      if (std::min(-xi, ch.half_width - std::abs(f.eta(x))) > 0.5 * w) err_away += e, ++read_away;
      m0 += reflected, m1 += xi * reflected, x0 += exact, x1 += xi * exact;
    }
  return {err / (a * read), err_away / (a * read_away), m1 / m0 - x1 / x0};
}

// The orders of h = w/4, w/8, w/16 (4 to 16 cells per pulse half-width): of the whole strip's
// error, of its part more than w/2 from the walls, and the reflected pulse's shift in cells.
struct Orders {
  std::array<double, 2> all{}, away{};
  std::array<double, 3> shift_cells{};
};
// levels = 2: h = w/4, w/8 only (the second order and the last shift are then 0).
Orders orders(const Channel& ch, InterfaceOrder order, int levels = 3) {
  std::array<ChannelError, 3> e{};
  Orders o;
  for (int k = 0; k < 3; ++k) {
    const double h = w / (4 << k);
    e[k] = k < levels ? channel_error(ch, h, order) : e[k - 1];
    o.shift_cells[k] = k < levels ? e[k].pulse_shift / h : 0.0;
  }
  for (int k = 0; k < 2; ++k) {
    o.all[k] = std::log2(e[k].all / e[k + 1].all);
    o.away[k] = std::log2(e[k].away / e[k + 1].away);
  }
  std::printf("wall at %.0f deg, channel half-width %.1f w, %s-order flux: error %.3e %.3e %.3e, "
              "orders %.2f %.2f; away from the walls %.3e %.3e %.3e, orders %.2f %.2f; reflected "
              "pulse shifted %.2f %.2f %.2f cells\n",
              ch.degrees, ch.half_width / w, order == InterfaceOrder::first ? "first" : "second",
              e[0].all, e[1].all, e[2].all, o.all[0], o.all[1], e[0].away, e[1].away, e[2].away,
              o.away[0], o.away[1], o.shift_cells[0], o.shift_cells[1], o.shift_cells[2]);
  return o;
}

// Walls on the grid's axes (0 degrees) but inside cells on both axes: the end wall 0.35 of a cell
// past a face (theta 0.85), the side walls at theta 0.3 and 0.7. The 2D machinery (crossings on
// both axes, the corners, the wave running along the side walls) is then as good as in 1D:
// measured second-order flux 2.11, 2.13 with the reflected pulse in place (shift -0.01, 0.03,
// 0.03 cells); first-order flux 1.16, 1.05 with the pulse displaced by a constant -0.69 cells
// (the wall on the face: an O(h) position error, i.e. first order). Bounds: 1.8; broken on
// purpose, the former face state W_i + (W* - W_i) / (2 theta) reads 1.36, 0.98 (shift 0.35
// cells) and fails.
TEST(EmbeddedWallAngle, GridAlignedWallsInsideCellsSecondOrder) {
  const Channel aligned{0.0, 1.5 * w, 1.5 * w, {0.35, 0.2}};
  const Orders second = orders(aligned, InterfaceOrder::second);
  for (double o : second.all) EXPECT_GE(o, 1.8);
  EXPECT_LT(std::abs(second.shift_cells[2]), 0.05);
  const Orders first = orders(aligned, InterfaceOrder::first);
  for (double o : first.all) {
    EXPECT_GT(o, 0.85);
    EXPECT_LT(o, 1.3);
  }
  EXPECT_GT(std::abs(first.shift_cells[2]), 0.5); // a constant fraction of a cell
  EXPECT_LT(std::abs(first.shift_cells[2] - first.shift_cells[1]), 0.02);
}

// The end wall alone at 45 degrees (a channel L = 6 w wide, read over |eta| < w/2: the side walls'
// error does not reach the strip by t_end), every crossing at one theta on every level (snap),
// h = w/4 and w/8, at two grid offsets: every crossing at theta >= 0.25, and every crossing below
// 0.25 (where the former W_i + (W* - W_i) / (2 max(theta, 0.25)) misplaced the wall: 1.08, the
// pulse 0.21, 0.20 cells nearer the wall). Measured second-order flux 2.22 and 2.10 (shifts
// 0.02 and -0.03 cells), first-order flux 1.16 (-0.34, -0.35 cells: the wall on the faces).
// Bounds as in 1D; a constant shift of the pulse in cells is the O(h) position error's
// signature. Broken on purpose: the former face state reads 1.36 and 1.54 (shifts 0.15, 0.07
// cells) and fails both.
TEST(EmbeddedWallAngle, EndWallAtFortyFiveDegrees) {
  const Orders above = orders({45.0, 6 * w, 0.5 * w, {0.45, 0.3}, true}, InterfaceOrder::second, 2);
  EXPECT_GE(above.all[0], 1.8);
  EXPECT_LT(std::abs(above.shift_cells[1]), 0.1);
  const Orders face = orders({45.0, 6 * w, 0.5 * w, {0.45, 0.3}, true}, InterfaceOrder::first, 2);
  EXPECT_GT(face.all[0], 0.85);
  EXPECT_LT(face.all[0], 1.3);
  const Orders below = orders({45.0, 6 * w, 0.5 * w, {0.0, 0.15}, true}, InterfaceOrder::second, 2);
  EXPECT_GE(below.all[0], 1.8);
  EXPECT_LT(std::abs(below.shift_cells[1]), 0.1);
}

// The same end wall closing a narrow channel (L = 1.5 w, read over the whole width): side walls
// along which the wave runs. W* of the cell's own state keeps the cell's tangential velocity and
// pressure, i.e. the state where the wave has moved on by (n . e) h along the wall, an O(h) error
// of the face's fluxes (zero on grid-aligned walls, where n . e = 0 for the faces the side walls
// cross): with it (the W_i-based star, same face state) the flux reads 0.75, 0.99 with the pulse
// 0.98, 0.97, 0.91 cells nearer the wall. The star of the state reconstructed at the crossing
// removes that: measured 1.64, 1.40 (more than w/2 from the walls 1.68, 1.75), pulse 0.20, 0.11,
// 0.13 cells, errors 5.2e-2, 1.7e-2, 6.3e-3 of the amplitude. Not yet second order (docs/
// model.md 7.2.2), hence bounds 1.3 on the orders and 0.3 cells on the shift, which the W_i-based
// star fails (broken on purpose: crossing_state returning W_i).
TEST(EmbeddedWallAngle, ObliqueSideWallsAtFortyFiveDegrees) {
  const Orders o = orders({45.0, 1.5 * w, 1.5 * w, {0.45, 0.3}, true}, InterfaceOrder::second);
  for (double x : o.all) EXPECT_GT(x, 1.3);
  for (double s : o.shift_cells) EXPECT_LT(std::abs(s), 0.3);
}

// At 25 degrees (measured in session 15). First-order flux: first order (0.87, 1.20), the
// reflected pulse lagging by a constant fraction of a cell (0.45, 0.55, 0.43 cells nearer the
// wall): the wall on the faces. Second-order flux: the pulse in place (0.05, 0.02, -0.05 cells;
// -0.10 to -0.22 before session 14's corner rule, docs/model.md 7.2.2; with the W_i-based star
// 0.45, 0.42, 0.30) and the error about half the first-order flux's (4.2e-2, 1.6e-2, 7.6e-3), but
// its order still about 1 (1.42, 1.05; more than w/2 from the walls 1.59, 1.23): an error
// that is not a position error of the wall and is carried by the whole reflected wave (docs/
// model.md 7.2.2). Bound for a first-order pair: with e(h) = C1 h + C2 h^2 the pair's order is
// 1 + log2((1 + r) / (1 + r / 2)), r = C2 h / C1 at the coarser h; [0.7, 1.3] holds while |r| <=
// 0.4 at h = w/4, i.e. while the O(h) error is at least 2.5 times the O(h^2) one; the second-order
// flux's coarse pair gets 1.4 (its O(h) constant is half as large). A recovered second order
// fails the test (the finest pair leaves the band), and so does a displaced pulse (broken on
// purpose: the W_i-based star's 0.45, 0.42 cells fail the 0.25 bound).
TEST(EmbeddedWallAngle, TwentyFiveDegreesPulseInPlaceOrderStillOne) {
  for (auto order : {InterfaceOrder::first, InterfaceOrder::second}) {
    const char* name = order == InterfaceOrder::first ? "first" : "second";
    const Orders o = orders(Channel{}, order);
    const bool second = order == InterfaceOrder::second;
    EXPECT_GT(o.all[0], 0.7) << name;
    EXPECT_LT(o.all[0], second ? 1.5 : 1.3) << name;
    EXPECT_GT(o.all[1], 0.7) << name;
    EXPECT_LT(o.all[1], 1.3) << name;
    for (double s : o.shift_cells) {
      if (second) {
        EXPECT_LT(std::abs(s), 0.25) << name;
      } else {
        EXPECT_GT(s, 0.3) << name;
        EXPECT_LT(s, 0.9) << name;
      }
    }
  }
}

// The end wall alone (about 40 s, not in make test; --gtest_also_run_disabled_tests): a channel
// so wide (L = 10 w) that no side wall's error reaches the strip |eta| < w/2 by t_end (c0 t_end =
// 5 w). Measured at 25 degrees: first-order flux 1.36, 0.90; second-order flux 1.62, 0.81. At 45
// degrees: 1.93, 0.99 and 2.51, 0.79; with L = 8 w 1.78, 2.27 and 2.26, 3.02. The grid is not
// snapped, so each level cuts the wall at another offset (at 45 degrees with L = 10 w every
// crossing of the coarsest level lies below theta_min, none of the finer ones): the pairs mix
// offsets. EndWallAtFortyFiveDegrees measures one offset at a time.
TEST(EmbeddedWallAngle, DISABLED_EndWallAlone) {
  for (double degrees : {25.0, 45.0})
    for (auto order : {InterfaceOrder::first, InterfaceOrder::second})
      orders({degrees, 10 * w, 0.5 * w}, order);
}

} // namespace
} // namespace shockfrac::coupling
