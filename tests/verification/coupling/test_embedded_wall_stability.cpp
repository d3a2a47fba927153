// Stability of the embedded-boundary flux (physics.md 3.2; docs/model.md 7.2.2) in a closed rigid
// cavity: a disc (2D) or a sphere (3D) of water cut out of a solid that fills the rest of the
// grid, an acoustic pulse off its centre; the wall meets the grid at every angle and offset.
// Inviscid acoustics keep the perturbation energy
//   E' = sum (p - <p>)^2 / (2 rho0 c0^2) + rho0 |v|^2 / 2
// (about the mean pressure, which the non-conservative wall flux lets drift); the scheme's
// dissipation lowers it. A growing wall mode raises it by orders of magnitude in tens of crossings.
// A rotated cube adds concave corners, where three oblique walls meet (docs/model.md 7.2.2,
// "Corners").
#include "coupling/solver_adapters.hpp"
#include "fluid/fluid_solver.hpp"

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
constexpr double R = 1e-3; // cavity radius (m)

// A square far larger than the grid (counter-clockwise) with a polygonal disc hole (clockwise).
Surface disc_cavity(int segments) {
  Surface s;
  s.geometry = Geometry::two_d;
  const double big = 100 * R;
  s.x = {{-big, -big, 0}, {big, -big, 0}, {big, big, 0}, {-big, big, 0}};
  s.faces = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  for (int k = 0; k < segments; ++k) {
    const double a = -2.0 * std::numbers::pi * k / segments;
    s.x.push_back({R * std::cos(a), R * std::sin(a), 0.0});
  }
  for (int k = 0; k < segments; ++k)
    s.faces.push_back({std::uint32_t(4 + k), std::uint32_t(4 + (k + 1) % segments), 0});
  s.v.assign(s.x.size(), Vec3{});
  return s;
}

// A box far larger than the grid with a sphere of radius R cut out (3D): latitude-longitude
// triangles, each oriented with its normal out of the solid (into the sphere, out of the box).
Surface sphere_cavity(int rings) {
  Surface s;
  s.geometry = Geometry::three_d;
  const double big = 100 * R;
  for (int c = 0; c < 8; ++c)
    s.x.push_back({c & 1 ? big : -big, c & 2 ? big : -big, c & 4 ? big : -big});
  const std::vector<std::array<std::uint32_t, 4>> sides{{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                        {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (const auto& q : sides)
    tris.push_back({q[0], q[1], q[2]}), tris.push_back({q[0], q[2], q[3]});
  const auto first = std::uint32_t(s.x.size());
  const int segs = 2 * rings;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segs; ++j) {
      const double th = std::numbers::pi * i / rings, ph = 2 * std::numbers::pi * j / segs;
      s.x.push_back(
          {R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph), R * std::cos(th)});
    }
  auto at = [&](int i, int j) { return first + std::uint32_t(i * segs + (j % segs)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      if (i > 0) tris.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i < rings - 1) tris.push_back({at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
    }
  s.v.assign(s.x.size(), Vec3{});
  for (auto t : tris) { // the box's normals away from the centre, the sphere's toward it
    s.faces.push_back(t);
    const Vec3 n = face_normal(s, s.faces.size() - 1);
    const Vec3& a = s.x[t[0]];
    const bool outward = n[0] * a[0] + n[1] * a[1] + n[2] * a[2] > 0;
    if (outward != (t[0] < first)) s.faces.back() = {t[0], t[2], t[1]};
  }
  return s;
}

// A box far larger than the grid with a cube of half-width 0.8 R cut out, rotated by 0.35, 0.5
// and 0.2 rad about x, y and z so that no face, edge or corner lies along the grid: twelve
// triangles, each oriented with its normal out of the solid.
Surface cube_cavity() {
  Surface s;
  s.geometry = Geometry::three_d;
  const double big = 100 * R, half = 0.8 * R;
  const double a = 0.35, b = 0.5, c = 0.2;
  auto rotate = [&](const Vec3& v) { // Rz(c) Ry(b) Rx(a) v
    const Vec3 x{v[0], std::cos(a) * v[1] - std::sin(a) * v[2],
                 std::sin(a) * v[1] + std::cos(a) * v[2]};
    const Vec3 y{std::cos(b) * x[0] + std::sin(b) * x[2], x[1],
                 -std::sin(b) * x[0] + std::cos(b) * x[2]};
    return Vec3{std::cos(c) * y[0] - std::sin(c) * y[1], std::sin(c) * y[0] + std::cos(c) * y[1],
                y[2]};
  };
  for (int k = 0; k < 8; ++k)
    s.x.push_back({k & 1 ? big : -big, k & 2 ? big : -big, k & 4 ? big : -big});
  for (int k = 0; k < 8; ++k)
    s.x.push_back(rotate({k & 1 ? half : -half, k & 2 ? half : -half, k & 4 ? half : -half}));
  const std::vector<std::array<std::uint32_t, 4>> sides{{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                        {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  s.v.assign(s.x.size(), Vec3{});
  for (std::uint32_t first : {0u, 8u})
    for (const auto& q : sides)
      for (const std::array<std::uint32_t, 3> t :
           {std::array{q[0], q[1], q[2]}, std::array{q[0], q[2], q[3]}}) {
        s.faces.push_back({first + t[0], first + t[1], first + t[2]});
        const Vec3 n = face_normal(s, s.faces.size() - 1);
        const Vec3& p = s.x[first + t[0]];
        const bool outward = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] > 0;
        if (outward != (first == 0)) s.faces.back() = {first + t[0], first + t[2], first + t[1]};
      }
  return s;
}

struct Energy {
  double acoustic = 0, speed_max = 0; // E' (J per m of depth in 2D, J in 3D), largest |v| (m/s)
  double mass = 0;                    // sum of rho over the active cells (kg per cell volume)
};

// E' about the mean pressure of the active cells, and their largest speed.
Energy perturbation_energy(const fluid::FluidSolver& fluid) {
  std::vector<fluid::Primitive> cells;
  const fluid::IndexBox b = fluid.grid().interior();
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const std::size_t c = fluid.grid().index(i, j, k);
        if (fluid.active()[c]) cells.push_back(fluid.cell_state(c));
      }
  double p_mean = 0;
  for (const auto& q : cells) p_mean += q.p / double(cells.size());
  Energy e;
  for (const auto& q : cells) {
    const double dp = q.p - p_mean, v2 = q.u * q.u + q.v * q.v + q.w * q.w;
    e.acoustic += dp * dp / (2 * rho0 * c0 * c0) + 0.5 * rho0 * v2;
    e.mass += q.rho;
    e.speed_max = std::max(e.speed_max, std::sqrt(v2));
  }
  return e;
}

// The growth over `crossings` acoustic crossings (2R / c0) of the disc or the sphere on a grid of
// cell size h (offset against the cavity by a fraction of a cell): the largest E'(t) / E'(0) after
// the first crossing and the largest speed relative to the first crossing's.
struct Growth {
  double energy = 0, speed = 0;
};

// The water of a cavity test: a box from -half_width to about +half_width on each axis of cell
// size h, offset against the cavity by a fraction of a cell, MP5, at rest at ambient.
fluid::FluidOptions cavity_water(Geometry geometry, double h, double half_width) {
  fluid::FluidOptions fo;
  fo.geometry = geometry;
  fo.grid.h = h;
  const std::array<double, 3> offset{0.31, 0.17, 0.23};
  const int dims = geometry == Geometry::three_d ? 3 : 2;
  fo.grid.symmetry = {false, false}; // the whole cavity (3D; 2D has no planes)
  fo.grid.min.assign(dims, 0.0), fo.grid.max.assign(dims, 0.0);
  for (int d = 0; d < dims; ++d) {
    fo.grid.min[d] = -half_width + offset[d] * h;
    fo.grid.max[d] = fo.grid.min[d] + std::ceil(2 * half_width / h) * h;
  }
  fo.initial.type = fluid::InitialType::ambient;
  fo.scheme.limiter = fluid::Limiter::mp5;
  return fo;
}

Growth growth(double h, InterfaceOrder order, double crossings, bool sphere = false) {
  fluid::FluidSolver fluid(cavity_water(sphere ? Geometry::three_d : Geometry::two_d, h, 1.2 * R),
                           std::nullopt);
  const double a = 1e5, w = 0.15 * R; // a Gaussian pulse off the centre
  fluid.set_state([&](const std::array<double, 3>& x) {
    const double dx = x[0] - 0.3 * R, dy = x[1] - 0.1 * R, dz = sphere ? x[2] - 0.2 * R : 0.0;
    const double dp = a * std::exp(-(dx * dx + dy * dy + dz * dz) / (w * w));
    return fluid::Primitive{rho0 + dp / (c0 * c0), 0, 0, 0, p0 + dp};
  });
  Intersector walls(make_lattice(fluid.grid()), 0.25, 1);
  walls.search(sphere ? sphere_cavity(48) : disc_cavity(400));
  fluid.set_active(walls.active());
  FiverFluxes fluxes(walls, order);
  const double crossing = 2 * R / c0, t_end = crossings * crossing;
  const Energy e0 = perturbation_energy(fluid);
  Growth g;
  double speed_1 = 0;
  for (double next = crossing; fluid.time() < t_end * (1 - 1e-14);) {
    fluid.advance(std::min(fluid.stable_dt(), t_end - fluid.time()), &fluxes);
    if (fluid.time() < next * (1 - 1e-12)) continue;
    const Energy e = perturbation_energy(fluid);
    if (speed_1 == 0) speed_1 = e.speed_max;
    g.energy = std::max(g.energy, e.acoustic / e0.acoustic);
    g.speed = std::max(g.speed, e.speed_max / speed_1);
    if (g.energy > 1e3) break; // grown: no need to go on
    next += crossing;
  }
  std::printf("%s, h = R/%.0f, %s-order flux, %.0f crossings: largest E'/E'(0) %.3f, largest speed "
              "%.3f of the first crossing's\n",
              sphere ? "sphere" : "disc", R / h,
              order == InterfaceOrder::first ? "first" : "second", crossings, g.energy, g.speed);
  return g;
}

// 20 crossings at 20 and 40 cells per radius (the growth per crossing rises as h falls). Measured:
// first-order flux E'/E'(0) at most 0.70 and 0.92, second-order flux 0.79 and 0.96 (the first
// crossing's, the pulse spread over the disc; before session 14's corner rule 0.74, 0.96, 0.82 and
// 1.00, over 30 crossings 1.08 at R/40), no speed above the first crossing's. Bounds 2 and 3.
// Broken on purpose: the crossing state with all of its normal velocity increment (session 11's
// scheme, likely what stopped the big 3D run at 9 us) grows 4e5-fold in 15 crossings at R/20 and
// 3e9-fold at R/40; with (n . e)^4 of it, 34-fold in 15 at R/40.
TEST(EmbeddedWallStability, RigidDiscCavityDoesNotGrow) {
  for (double h : {R / 20, R / 40})
    for (auto order : {InterfaceOrder::first, InterfaceOrder::second}) {
      const Growth g = growth(h, order, 20);
      EXPECT_LT(g.energy, 2.0) << "h = R/" << R / h;
      EXPECT_LT(g.speed, 3.0) << "h = R/" << R / h;
    }
}

// The same in 3D: a sphere (48 rings) in a box of water 2.4 R wide, 10 cells per radius, 20
// crossings, the second-order flux. Measured 0.29 (0.30 before session 14; 16 cells per radius:
// 0.67; the first-order flux 0.26 and 0.58). Broken on purpose, session 11's crossing state:
// 149-fold at 10 cells per radius, 9.3e3-fold at 16 (the speeds 155- and 1086-fold).
TEST(EmbeddedWallStability, RigidSphereCavityDoesNotGrow) {
  const Growth g = growth(R / 10, InterfaceOrder::second, 20, true);
  EXPECT_LT(g.energy, 2.0);
  EXPECT_LT(g.speed, 3.0);
}

// Water in the rotated cube (14 cells per R, the cube 1.6 R wide), at first moving at 20 m/s
// toward one of its corners, sloshing for 12 crossings (1.6 R / c0 each) with the second-order
// flux and without the cavitation cut-off (the flow falls to about -30 MPa behind it, which the
// model's water carries): E'(0) is the initial kinetic energy. Measured: the largest E'/E'(0)
// 0.86, the largest speed 1.00 of the first crossing's (1.03 before session 15's corner cells),
// the water's mass within 2.1e-4 of its initial value (the wall fluxes do not conserve it; the
// corner cells change it little here). Broken on purpose, the star of
// u_L = V . n on every face (before session 14): the run stops at 8.97 us (the ninth crossing)
// on p + p_inf < 0 in a corner cell (at a mean of -24 MPa the speeds reached 176 m/s by the
// sixth crossing).
TEST(EmbeddedWallStability, RigidCubeCavityCornersDoNotGrow) {
  fluid::FluidOptions fo = cavity_water(Geometry::three_d, R / 14, 1.5 * R);
  fo.cavitation.model = fluid::CavitationModel::none;
  fluid::FluidSolver fluid(fo, std::nullopt);
  const double u = 20.0 / std::sqrt(3.0);
  fluid.set_state([&](const std::array<double, 3>&) {
    return fluid::Primitive{rho0, u, u, u, p0};
  });
  Intersector walls(make_lattice(fluid.grid()), 0.25, 1);
  walls.search(cube_cavity());
  fluid.set_active(walls.active());
  FiverFluxes fluxes(walls, InterfaceOrder::second);
  const double crossing = 1.6 * R / c0;
  const Energy e0 = perturbation_energy(fluid);
  double energy = 0, speed = 0, speed_1 = 0, mass = 0;
  for (int n = 1; n <= 12; ++n) {
    while (fluid.time() < n * crossing * (1 - 1e-12))
      fluid.advance(std::min(fluid.stable_dt(), n * crossing - fluid.time()), &fluxes);
    const Energy e = perturbation_energy(fluid);
    if (n == 1) speed_1 = e.speed_max;
    energy = std::max(energy, e.acoustic / e0.acoustic);
    speed = std::max(speed, e.speed_max / speed_1);
    mass = std::max(mass, std::abs(e.mass / e0.mass - 1));
  }
  std::printf("cube, h = R/14, second-order flux, 12 crossings: largest E'/E'(0) %.3f, largest "
              "speed %.3f of the first crossing's, largest mass change %.2e\n",
              energy, speed, mass);
  EXPECT_LT(energy, 1.5);
  EXPECT_LT(speed, 3.0);
  EXPECT_LT(mass, 1e-3);
}

} // namespace
} // namespace shockfrac::coupling
