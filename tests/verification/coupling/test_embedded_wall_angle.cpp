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
  double half_width = 1.5 * w; // L
  double strip = 1.5 * w;      // the error is read over |eta| < strip
};

// Mean |p' - exact| over a, over the active cells of the strip with -5 w < xi < 0, on a grid of
// cell size h covering -depth < xi < w/2, |eta| < L + w/2.
double channel_error(const Channel& ch, double h, InterfaceOrder order) {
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
  double err = 0.0;
  int read = 0;
  const fluid::IndexBox b = fluid.grid().interior();
  for (int j = b.lo[1]; j < b.hi[1]; ++j)
    for (int i = b.lo[0]; i < b.hi[0]; ++i) {
      const std::size_t c = fluid.grid().index(i, j, 0);
      const auto x = fluid.grid().centre(c);
      const double xi = f.xi(x);
      if (!fluid.active()[c] || xi < -measured_depth || std::abs(f.eta(x)) > ch.strip) continue;
      err +=
          std::abs(fluid.cell_state(c).p - p0 - pulse(xi - c0 * t_end) - pulse(-xi - c0 * t_end));
      ++read;
    }
  return err / (a * read);
}

// The two orders of h = w/4, w/8, w/16 (4 to 16 cells per pulse half-width).
std::array<double, 2> orders(const Channel& ch, InterfaceOrder order) {
  std::array<double, 3> e{};
  for (int k = 0; k < 3; ++k) e[k] = channel_error(ch, w / (4 << k), order);
  const std::array<double, 2> o{std::log2(e[0] / e[1]), std::log2(e[1] / e[2])};
  std::printf("wall at %.0f deg, channel half-width %.1f w, %s-order flux: error %.3e %.3e %.3e, "
              "orders %.2f %.2f\n",
              ch.degrees, ch.half_width / w, order == InterfaceOrder::first ? "first" : "second",
              e[0], e[1], e[2], o[0], o[1]);
  return o;
}

// At 25 degrees both variants are first order (measured: first-order flux 0.93, 1.09; second-order
// flux 0.92, 0.94): unlike the 1D and tube tests, the angled walls lose the second-order
// variant's order (docs/model.md, measured orders). Bound: with e(h) = C1 h + C2 h^2 the pair's
// order is 1 + log2((1 + r) / (1 + r / 2)), r = C2 h / C1 at the coarser h; [0.7, 1.3] holds while
// |r| <= 0.4 at h = w/4, i.e. while the O(h) wall error is at least 2.5 times the O(h^2) one. A
// recovered second order (or a scheme that stops converging) leaves the band and fails the test.
TEST(EmbeddedWallAngle, BothFluxesFirstOrderAtTwentyFiveDegrees) {
  for (auto order : {InterfaceOrder::first, InterfaceOrder::second})
    for (double o : orders(Channel{}, order)) {
      EXPECT_GT(o, 0.7) << (order == InterfaceOrder::first ? "first" : "second");
      EXPECT_LT(o, 1.3) << (order == InterfaceOrder::first ? "first" : "second");
    }
}

// The end wall alone (about 40 s, not in make test; --gtest_also_run_disabled_tests): a channel
// so wide (L = 10 w) that no side wall's error reaches the strip |eta| < w/2 by t_end (c0 t_end =
// 5 w). Measured at 25 degrees: first-order flux 1.36, 0.90; second-order flux 1.62, 0.81 (the
// same within 0.03 with L = 8 w: the side walls are out of reach). At 45 degrees (every crossing
// at one offset): 1.93, 0.99 and 2.51, 0.79; with L = 8 w (another offset) 1.78, 2.27 and 2.26,
// 3.02.
TEST(EmbeddedWallAngle, DISABLED_EndWallAlone) {
  for (double degrees : {25.0, 45.0})
    for (auto order : {InterfaceOrder::first, InterfaceOrder::second})
      orders({degrees, 10 * w, 0.5 * w}, order);
}

} // namespace
} // namespace shockfrac::coupling
