// Fluid cells the grid cannot fill from the far field: gaps narrower than min_gap cells and
// closed pockets stay inactive; wide gaps, the far field and intact bodies are untouched; the
// axis and the symmetry planes are not far field.
#include "coupling/fluid_reach.hpp"
#include "coupling/intersector.hpp"
#include "shapes.hpp"

#include <gtest/gtest.h>
#include <random>

namespace shockfrac::coupling {
namespace {

std::vector<double> uniform(int n, double h) {
  std::vector<double> c;
  for (int i = 0; i < n; ++i) c.push_back((i + 0.5) * h);
  return c;
}

// A 2D (x, r) lattice of 16 x 10 cells with a body on the axis: i in [3, 12], j in [0, 5].
struct Slab {
  Lattice l = Lattice::dense(Geometry::axisymmetric, {uniform(16, 1.0), uniform(10, 1.0), {}});
  std::vector<std::uint8_t> active = std::vector<std::uint8_t>(l.storage, 1);
  Slab() {
    for (int j = 0; j <= 5; ++j)
      for (int i = 3; i <= 12; ++i) set(i, j, 0);
  }
  void set(int i, int j, std::uint8_t v) { active[l.index(i, j, 0)] = v; }
  int at(int i, int j) const { return active[l.index(i, j, 0)]; }
};

TEST(FluidReach, NarrowSlotClosesWideSlotStays) {
  Slab s;
  for (int j = 3; j <= 5; ++j) {
    s.set(5, j, 1);                  // one cell wide, open to the exterior at j = 6
    s.set(9, j, 1), s.set(10, j, 1); // two cells wide
  }
  Slab one = s;
  EXPECT_EQ(close_unreachable_fluid(s.l, 2, s.active), 3u);
  for (int j = 3; j <= 5; ++j) {
    EXPECT_EQ(s.at(5, j), 0) << j;
    EXPECT_EQ(s.at(9, j), 1) << j;
    EXPECT_EQ(s.at(10, j), 1) << j;
  }
  // min_gap 1: nothing but closed pockets; these slots are open.
  EXPECT_EQ(close_unreachable_fluid(one.l, 1, one.active), 0u);
  EXPECT_EQ(one.at(5, 4), 1);
}

TEST(FluidReach, WaterAgainstTheDomainSidesStays) {
  // Three columns of water between the body and the far-field side x = 0, four rows above it:
  // thinner than 4-cell blocks, but the far field beyond the side is water.
  Slab s;
  EXPECT_EQ(close_unreachable_fluid(s.l, 4, s.active), 0u);
  // On the axis a one-cell slit is two cells wide with its mirror image: it stays at min_gap 2.
  Slab axis;
  for (int i = 3; i <= 12; ++i) axis.set(i, 0, 1);
  EXPECT_EQ(close_unreachable_fluid(axis.l, 2, axis.active), 0u);
  EXPECT_EQ(close_unreachable_fluid(axis.l, 3, axis.active), 10u);
}

TEST(FluidReach, ClosedPocketAndAxisPocketClose) {
  Slab s;
  s.set(6, 2, 1), s.set(7, 2, 1), s.set(6, 3, 1), s.set(7, 3, 1); // 2 x 2, sealed
  s.set(4, 0, 1), s.set(5, 0, 1), s.set(4, 1, 1), s.set(5, 1, 1); // on the axis, sealed
  const std::size_t fluid_before = std::size_t(std::count(s.active.begin(), s.active.end(), 1));
  EXPECT_EQ(close_unreachable_fluid(s.l, 2, s.active), 8u);
  EXPECT_EQ(std::size_t(std::count(s.active.begin(), s.active.end(), 1)), fluid_before - 8);
  EXPECT_EQ(s.at(6, 2) + s.at(7, 3) + s.at(4, 0) + s.at(5, 1), 0);
  EXPECT_EQ(s.at(0, 0), 1); // the far field, on the axis too
  EXPECT_EQ(s.at(15, 9), 1);
}

TEST(FluidReach, ThreeDSymmetryPlanesAreNotFarField) {
  Lattice l =
      Lattice::dense(Geometry::three_d, {uniform(8, 1.0), uniform(8, 1.0), uniform(8, 1.0)});
  std::vector<std::uint8_t> a(l.storage, 1);
  // A body filling i in [2, 5] and j, k < 6, with a 2 x 2 x 2 chamber touching the planes y = 0
  // and z = 0 only, and a one-cell channel from the top (j = 6) down into the body.
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 2; i <= 5; ++i) a[l.index(i, j, k)] = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 3; i <= 4; ++i) a[l.index(i, j, k)] = 1;
  for (int j = 3; j < 6; ++j) a[l.index(3, j, 3)] = 1;
  EXPECT_EQ(close_unreachable_fluid(l, 2, a), 8u + 3u);
  EXPECT_EQ(a[l.index(3, 0, 0)], 0);
  EXPECT_EQ(a[l.index(3, 4, 3)], 0);
  EXPECT_EQ(a[l.index(0, 0, 0)], 1);
  EXPECT_EQ(a[l.index(7, 7, 7)], 1);
  EXPECT_EQ(a[l.index(2, 6, 0)], 1); // fluid on top of the body, one cell above it
}

// A direct reference: a fluid cell stays if some w^d block of cells around it is all fluid
// (water beyond a far-field side, the mirror image beyond the axis or a symmetry plane) and a
// face-connected path of such cells joins it to a far-field side.
std::vector<std::uint8_t> reference_closing(const Lattice& l, int w,
                                            const std::vector<std::uint8_t>& active) {
  const auto n = l.cells();
  const int dims = dimensions(l.geometry);
  auto far = [&](int a, bool upper) {
    return upper || a == 0 || (a == 1 && l.geometry == Geometry::two_d);
  };
  auto fluid = [&](std::array<int, 3> c) {
    for (int a = 0; a < dims; ++a) {
      if (c[a] < 0 && !far(a, false)) c[a] = -1 - c[a];
      if (c[a] < 0 || c[a] >= n[a]) return true;
    }
    return active[l.index(c[0], c[1], c[2])] != 0;
  };
  const int wy = dims >= 2 ? w : 1, wz = dims == 3 ? w : 1;
  std::vector<std::uint8_t> keep(l.storage, 0);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (!active[l.index(i, j, k)]) continue;
        bool in_block = false;
        for (int ok = 0; ok < wz && !in_block; ++ok)
          for (int oj = 0; oj < wy && !in_block; ++oj)
            for (int oi = 0; oi < w && !in_block; ++oi) {
              bool all = true; // the block with corner (i - oi, j - oj, k - ok)
              for (int c = 0; c < wz && all; ++c)
                for (int b = 0; b < wy && all; ++b)
                  for (int a = 0; a < w && all; ++a)
                    all = fluid({i - oi + a, j - oj + b, k - ok + c});
              in_block = all;
            }
        keep[l.index(i, j, k)] = in_block ? 1 : 0;
      }
  std::vector<std::uint8_t> reached(l.storage, 0);
  std::vector<std::array<int, 3>> stack;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::array<int, 3> c{i, j, k};
        bool side = false;
        for (int a = 0; a < dims; ++a)
          side = side || (c[a] == 0 && far(a, false)) || c[a] == n[a] - 1;
        if (side && keep[l.index(i, j, k)]) reached[l.index(i, j, k)] = 1, stack.push_back(c);
      }
  while (!stack.empty()) {
    const auto c = stack.back();
    stack.pop_back();
    for (int a = 0; a < dims; ++a)
      for (int d = -1; d <= 1; d += 2) {
        auto q = c;
        q[a] += d;
        if (q[a] < 0 || q[a] >= n[a]) continue;
        const std::size_t at = l.index(q[0], q[1], q[2]);
        if (keep[at] && !reached[at]) reached[at] = 1, stack.push_back(q);
      }
  }
  return reached;
}

TEST(FluidReach, MatchesADirectReferenceOnRandomBodies) {
  // Porous bodies (a box of solid with random fluid cells and slits) anywhere in the lattice:
  // inside, on the axis or symmetry planes, against a far-field side. The solver works on the
  // body's box only; the reference on the whole lattice, cell by cell.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::array<Lattice, 3> lattices = {
      Lattice::dense(Geometry::axisymmetric, {uniform(22, 1.0), uniform(14, 1.0), {}}),
      Lattice::dense(Geometry::two_d, {uniform(18, 1.0), uniform(16, 1.0), {}}),
      Lattice::dense(Geometry::three_d, {uniform(12, 1.0), uniform(11, 1.0), uniform(10, 1.0)})};
  int closed_total = 0, cases = 0;
  for (const Lattice& l : lattices) {
    const auto n = l.cells();
    for (int trial = 0; trial < 12; ++trial) {
      std::array<int, 3> lo{}, hi{};
      for (int a = 0; a < 3; ++a) {
        const int len = std::max(1, int(n[a] * (0.3 + 0.5 * u(rng))));
        lo[a] = trial % 3 == 0 ? 0 : int(u(rng) * (n[a] - len + 1)); // on the lower sides
        if (trial % 4 == 1) lo[a] = n[a] - len;                      // on the upper sides
        hi[a] = lo[a] + len;
      }
      std::vector<std::uint8_t> active(l.storage, 1);
      const double porosity = 0.15 + 0.3 * u(rng);
      for (int k = lo[2]; k < hi[2]; ++k)
        for (int j = lo[1]; j < hi[1]; ++j)
          for (int i = lo[0]; i < hi[0]; ++i) active[l.index(i, j, k)] = u(rng) < porosity ? 1 : 0;
      for (int w = 1; w <= 4; ++w) {
        std::vector<std::uint8_t> a = active;
        const auto expected = reference_closing(l, w, active);
        const std::size_t closed = close_unreachable_fluid(l, w, a);
        std::size_t expected_closed = 0;
        for (std::size_t c = 0; c < l.storage; ++c) expected_closed += active[c] && !expected[c];
        EXPECT_EQ(closed, expected_closed) << int(l.geometry) << " trial " << trial << " w " << w;
        EXPECT_TRUE(a == expected) << int(l.geometry) << " trial " << trial << " w " << w;
        closed_total += int(closed);
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 3 * 12 * 4);
  EXPECT_GT(closed_total, 1000); // the cases close many cells, not none
}

// The cylinder's (x, r) contour with notches cut into the lateral surface: each notch is a
// polyline from (x_right, R) down and back up to (x_left, R), in the contour's direction.
Surface notched_cylinder(double L, double R, const std::vector<std::vector<Vec3>>& notches) {
  Surface s;
  s.geometry = Geometry::axisymmetric;
  s.x.push_back({L, 0, 0});
  s.x.push_back({L, R, 0});
  for (const auto& n : notches)
    for (const Vec3& p : n) s.x.push_back(p);
  s.x.push_back({0, R, 0});
  s.x.push_back({0, 0, 0});
  for (std::uint32_t k = 0; k + 1 < s.x.size(); ++k) s.faces.push_back({k, k + 1, 0});
  s.v.assign(s.x.size(), Vec3{});
  return s;
}

TEST(FluidReach, IntersectorClosesCracksTheGridCannotCarry) {
  const double h = 0.1, L = 6.0, R = 3.0;
  const Lattice l =
      Lattice::dense(Geometry::axisymmetric,
                     {test::stretched_centres(-2, 8, h, 0, 1), test::half_centres(5, h, 0, 1), {}});
  // Cell centres at (m + 0.5) h (x from -2): a notch over [4.0, 4.1] holds one column of centres,
  // [2.0, 2.4] four. The keyhole: a neck [1.07, 1.13] between centres, chamber [0.8, 1.3] below.
  const std::vector<std::vector<Vec3>> notches = {
      {{4.1, R, 0}, {4.1, R - 0.5, 0}, {4.0, R - 0.5, 0}, {4.0, R, 0}},
      {{2.4, R, 0}, {2.4, R - 0.5, 0}, {2.0, R - 0.5, 0}, {2.0, R, 0}},
      {{1.13, R, 0},
       {1.13, R - 0.3, 0},
       {1.3, R - 0.3, 0},
       {1.3, R - 0.8, 0},
       {0.8, R - 0.8, 0},
       {0.8, R - 0.3, 0},
       {1.07, R - 0.3, 0},
       {1.07, R, 0}}};
  const Surface s = notched_cylinder(L, R, notches);
  auto active_at = [&](const Intersector& x, double px, double pr) {
    const auto& cx = l.centre[0];
    const auto& cr = l.centre[1];
    const int i = int(std::lower_bound(cx.begin(), cx.end(), px - 0.5 * h) - cx.begin());
    const int j = int(std::lower_bound(cr.begin(), cr.end(), pr - 0.5 * h) - cr.begin());
    return x.active()[l.index(i, j, 0)] != 0;
  };
  Intersector closing(l, 0.25, 2), open(l, 0.25, 1);
  closing.search(s);
  open.search(s);
  EXPECT_FALSE(active_at(closing, 4.05, R - 0.25)); // one cell wide
  EXPECT_TRUE(active_at(open, 4.05, R - 0.25));
  EXPECT_TRUE(active_at(closing, 2.15, R - 0.25)); // four cells wide
  EXPECT_TRUE(active_at(closing, 2.35, R - 0.45));
  EXPECT_FALSE(active_at(closing, 1.05, R - 0.55)); // the chamber behind the neck
  EXPECT_FALSE(active_at(open, 1.05, R - 0.55));
  EXPECT_TRUE(active_at(closing, 3.05, R + 0.05)); // the water next to the body
  // 5 cells of the slot; the chamber: 5 x 5 centres.
  EXPECT_EQ(closing.closed_cells(), 5u + 25u);
  EXPECT_EQ(open.closed_cells(), 25u);
  Intersector standard(l); // the default, 4 cells: the four-cell notch still fills
  standard.search(s);
  EXPECT_TRUE(active_at(standard, 2.15, R - 0.25));
  EXPECT_EQ(standard.closed_cells(), 5u + 25u);
  // Every new active/inactive face has a crossing: borrowed from the crack walls or at the face
  // midpoint, with the normal into the fluid.
  for (const auto& f : closing.interface_faces()) EXPECT_LT(f.hit.normal[f.axis] * f.side, 1e-12);
}

} // namespace
} // namespace shockfrac::coupling
