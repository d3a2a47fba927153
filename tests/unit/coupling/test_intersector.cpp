// Intersector: classification of cylinders and spheres on stretched grids (3D slice and
// axisymmetric): inactive volume within one cell layer, no leaks, crossings on the surface,
// refresh and re-search, swept cells.
#include "coupling/intersector.hpp"
#include "shapes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace shockfrac::coupling {
namespace {

using test::half_centres;
using test::stretched_centres;
const double pi = std::numbers::pi;

struct Check {
  double volume_error = 0; // relative
  double layer_bound = 0;  // relative volume of one cell layer
  int misclassified_far = 0;
};

template <class Inside>
Check classify(const Surface& s, const Lattice& l, double body_volume, double area, double h,
               double sagitta, Inside inside) {
  Intersector x(l);
  x.search(s);
  Check c;
  c.volume_error = std::abs(x.inactive_volume() - body_volume) / body_volume;
  EXPECT_EQ(x.unmatched(), 0u);
  EXPECT_EQ(x.closed_cells(), 0u); // an intact convex body leaves no gap or pocket to close
  c.layer_bound = area * h / body_volume;
  const auto n = l.cells();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Vec3 p{l.centre[0][i], l.centre[1][j], l.centre[2][k]};
        const double d = inside(p); // signed distance, negative inside
        const bool act = x.active()[l.index(i, j, k)] != 0;
        if (std::abs(d) > sagitta && act != (d > 0)) ++c.misclassified_far;
      }
  // Every interface face's crossing lies on its edge and the normal points to the fluid.
  for (const auto& f : x.interface_faces()) {
    EXPECT_TRUE(f.matched) << f.axis << " " << f.hit.point[0] << " " << f.hit.point[1] << " "
                           << f.hit.point[2];
    EXPECT_GE(f.theta, 0.0);
    EXPECT_LE(f.theta, 1.0);
    EXPECT_LT(f.hit.normal[f.axis] * f.side, 0.0 + 1e-12);
  }
  return c;
}

TEST(Intersector, CylinderSlice3DStretched) {
  const double L = 10.34e-3, R = 4.715e-3, h = 0.4e-3;
  const Surface s = test::cylinder_slice(L, R, 30, 24, 12);
  auto l = Lattice::dense(Geometry::three_d, {stretched_centres(-1e-3, L + 1e-3, h, 6, 1.15),
                                              half_centres(R + 1e-3, h * 0.9, 6, 1.2),
                                              half_centres(R + 1e-3, h * 1.1, 6, 1.2)});
  const double phi = 0.5 * pi / 24, sag = R * (1 - std::cos(phi / 2));
  const double vol = L * 12.0 * R * R * std::sin(phi); // the polygonal quarter disc
  const double area = 0.5 * pi * R * L + 2 * 0.25 * pi * R * R;
  const Check c = classify(s, l, enclosed_volume(s), area, h, sag + 1e-12, [&](const Vec3& p) {
    const double r = std::hypot(p[1], p[2]);
    return std::max({r - R, -p[0], p[0] - L});
  });
  EXPECT_NEAR(enclosed_volume(s), vol, 1e-3 * vol);
  EXPECT_LT(c.volume_error, c.layer_bound);
  EXPECT_EQ(c.misclassified_far, 0);
  std::printf("cylinder 3D: volume error %.3g (one layer %.3g)\n", c.volume_error, c.layer_bound);
}

TEST(Intersector, SphereSlice3DStretched) {
  const double R = 3e-3, h = 0.3e-3;
  const Surface s = test::sphere_slice(R, 40, 20);
  auto l = Lattice::dense(Geometry::three_d, {stretched_centres(-R - 0.5e-3, R + 0.5e-3, h, 5, 1.2),
                                              half_centres(R + 0.5e-3, h, 5, 1.2),
                                              half_centres(R + 0.5e-3, h, 5, 1.2)});
  const double sag = R * (1 - std::cos(pi / 40));
  const Check c = classify(s, l, enclosed_volume(s), pi * R * R, h, sag + 1e-12,
                           [&](const Vec3& p) { return std::hypot(p[0], p[1], p[2]) - R; });
  EXPECT_NEAR(enclosed_volume(s), pi * R * R * R / 3.0, 0.01 * pi * R * R * R / 3.0);
  EXPECT_LT(c.volume_error, c.layer_bound);
  EXPECT_EQ(c.misclassified_far, 0);
  std::printf("sphere 3D: volume error %.3g (one layer %.3g)\n", c.volume_error, c.layer_bound);
}

TEST(Intersector, CylinderAxisymmetricStretched) {
  const double L = 10.34e-3, R = 4.715e-3, h = 0.25e-3;
  const Surface s = test::cylinder_contour(L, R, 50, 23);
  auto l = Lattice::dense(
      Geometry::axisymmetric,
      {stretched_centres(-1e-3, L + 1e-3, h, 8, 1.1), half_centres(R + 1e-3, h, 8, 1.1), {}});
  const double vol = 0.5 * R * R * L; // per radian
  const double area = R * L + R * R;  // per radian
  const Check c = classify(s, l, vol, area, h, 1e-12, [&](const Vec3& p) {
    return std::max({p[1] - R, -p[0], p[0] - L});
  });
  EXPECT_NEAR(enclosed_volume(s), vol, 1e-12 * vol);
  EXPECT_LT(c.volume_error, c.layer_bound);
  EXPECT_EQ(c.misclassified_far, 0);
  std::printf("cylinder axi: volume error %.3g (one layer %.3g)\n", c.volume_error, c.layer_bound);
}

TEST(Intersector, SphereAxisymmetricStretchedAndAxis) {
  const double R = 3e-3, h = 0.2e-3;
  const Surface s = test::circle_contour(R, 120);
  auto l = Lattice::dense(
      Geometry::axisymmetric,
      {stretched_centres(-R - 1e-3, R + 1e-3, h, 8, 1.15), half_centres(R + 1e-3, h, 8, 1.15), {}});
  const double vol = 2.0 * R * R * R / 3.0; // (4/3 pi R^3) / (2 pi)
  const double sag = R * (1 - std::cos(pi / 240));
  const Check c = classify(s, l, vol, R * R * 2.0, h, sag + 1e-12,
                           [&](const Vec3& p) { return std::hypot(p[0], p[1]) - R; });
  EXPECT_LT(c.volume_error, c.layer_bound);
  EXPECT_EQ(c.misclassified_far, 0);
  std::printf("sphere axi: volume error %.3g (one layer %.3g)\n", c.volume_error, c.layer_bound);
}

TEST(Intersector, RefreshMovesCrossingsAndResearchSweepsCells) {
  const double L = 4e-3, R = 2e-3, h = 0.25e-3;
  Surface s = test::cylinder_contour(L, R, 16, 8);
  auto l = Lattice::dense(
      Geometry::axisymmetric,
      {stretched_centres(-1e-3, L + 1e-3, h, 0, 1.0), half_centres(R + 1e-3, h, 0, 1.0), {}});
  Intersector x(l, 0.25);
  EXPECT_TRUE(x.update(s));
  const std::size_t inactive0 = x.inactive_cells();
  // A small rigid shift (0.1 h) with velocity: refresh only, points follow, velocity interpolated.
  for (auto& p : s.x) p[0] += 0.1 * h;
  for (auto& v : s.v) v = {3.0, 0.0, 0.0};
  EXPECT_FALSE(x.update(s));
  for (const auto& f : x.interface_faces()) {
    EXPECT_NEAR(f.hit.velocity[0], 3.0, 1e-12);
    if (f.axis == 0 && f.side == 1) {
      EXPECT_NEAR(f.hit.point[0], 0.1 * h, 1e-15);
    }
  }
  EXPECT_EQ(x.searches(), 1);
  // Shift the body by 1.2 h in +x: a re-search; the cells left behind at the proximal face are
  // swept (turned active).
  for (auto& p : s.x) p[0] += 1.1 * h;
  EXPECT_TRUE(x.update(s));
  EXPECT_EQ(x.searches(), 2);
  EXPECT_GT(x.swept().size(), 0u);
  for (std::size_t c : x.swept()) EXPECT_EQ(x.active()[c], 1);
  EXPECT_EQ(x.inactive_cells(), inactive0);
}

} // namespace
} // namespace shockfrac::coupling

TEST(Lattice, AxisIndexWithGhostLayers) {
  // A fluid grid's storage: 2 ghost layers per active axis around 7 x 5 interior cells.
  shockfrac::coupling::Lattice l;
  l.geometry = shockfrac::Geometry::axisymmetric;
  l.centre = {std::vector<double>(7), std::vector<double>(5), std::vector<double>{0.0}};
  l.stride = {1, 7 + 4, (7 + 4) * (5 + 4)};
  l.offset = 2 + 2 * l.stride[1];
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i) {
      EXPECT_EQ(l.axis_index(l.index(i, j, 0), 0), i);
      EXPECT_EQ(l.axis_index(l.index(i, j, 0), 1), j);
    }
}
