// The interface stars' mirror images (coupling/star_mirrors.hpp): in the axisymmetric plane (the
// axis r = 0 as the plane y = 0) the images are the stars of the far side of the axis, so a Gauss
// point near the axis averages an even field p0 + c r^2 over both sides (inverse-distance weights,
// load_transfer.hpp) exactly as it would in the whole plane; without them it sees one side only.
#include "coupling/load_transfer.hpp"
#include "coupling/star_mirrors.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace shockfrac::coupling {
namespace {

constexpr double bin = 0.1e-3, p0 = 1e5, c = 4e13; // c r^2: 10 MPa at r = 0.5 mm

// Stars on the front face x = 0 (normal -x) at r = (i + 1/2) d, i < n, on one side of the axis
// (sign +1) or both.
std::vector<InterfaceStar> front_face_stars(int n, bool both_sides) {
  const double d = 0.8 * bin;
  std::vector<InterfaceStar> stars;
  for (int side : {1, -1}) {
    if (side < 0 && !both_sides) break;
    for (int i = 0; i < n; ++i) {
      const double r = side * (i + 0.5) * d;
      stars.push_back({{0.0, r, 0.0}, {-1.0, 0.0, 0.0}, p0 + c * r * r, 1.5e6});
    }
  }
  return stars;
}

solid::SurfaceFace face_at(double r) {
  solid::SurfaceFace f;
  f.normal = {-1.0, 0.0, 0.0};
  f.n_gauss = 1;
  f.gauss[0].x = {0.0, r, 0.0};
  return f;
}

TEST(StarMirrors, AxisymmetricImagesAreTheFarSideOfTheAxis) {
  const double reach = 8 * bin;
  auto stars = front_face_stars(40, false); // out to 3.2 mm, beyond the reach
  add_mirror_images(stars, {.y = true, .z = false}, reach);
  int images = 0;
  for (const auto& s : stars) images += s.point[1] < 0;
  EXPECT_EQ(images, 10) << "the stars within 8 bins of the axis: r = 0.04 ... 0.76 mm";
  for (const auto& s : stars) EXPECT_EQ(s.normal[1], 0.0); // front-face normals stay -x

  const std::vector<solid::SurfaceFace> faces{face_at(0.2 * bin), face_at(0.5 * bin)};
  const auto both = front_face_stars(10, true);
  const GaussLoads mirrored = gauss_loads(faces, stars, bin, p0);
  const GaussLoads whole = gauss_loads(faces, both, bin, p0);
  const GaussLoads one_sided = gauss_loads(faces, front_face_stars(40, false), bin, p0);
  double one_sided_change = 0;
  for (int g = 0; g < 2; ++g) {
    const std::size_t i = std::size_t(g);
    EXPECT_NEAR(mirrored.p[i], whole.p[i], 1e-12 * c * bin * bin);
    EXPECT_NEAR(mirrored.impedance[i], whole.impedance[i], 1e-12 * 1.5e6);
    one_sided_change = std::max(one_sided_change, std::abs(one_sided.p[i] - whole.p[i]));
  }
  // An even field's images carry their originals' values: the one-sided average differs only in
  // its weights (measured: 122 Pa of 4e5 at r = 0.02 mm).
  EXPECT_GT(one_sided_change, 10.0);
}

TEST(StarMirrors, SlicePlanesImageEachStarOncePerPlaneAndOnceAcrossBoth) {
  std::vector<InterfaceStar> stars{{{1e-3, 0.1e-3, 0.2e-3}, {0.0, 0.6, 0.8}, 2e5, 1.5e6},
                                   {{1e-3, 5e-3, 0.1e-3}, {0.0, 0.0, 1.0}, 3e5, 1.5e6},
                                   {{1e-3, 5e-3, 5e-3}, {0.0, 1.0, 0.0}, 4e5, 1.5e6}};
  add_mirror_images(stars, {.y = true, .z = true}, 1e-3);
  ASSERT_EQ(stars.size(), 3u + 3u + 1u); // the first: y, z, both; the second: z; the third: none
  EXPECT_EQ(stars[3].point[1], -0.1e-3);
  EXPECT_EQ(stars[3].normal[1], -0.6);
  EXPECT_EQ(stars[4].point[2], -0.2e-3);
  EXPECT_EQ(stars[5].point[1], -0.1e-3);
  EXPECT_EQ(stars[5].point[2], -0.2e-3);
  EXPECT_EQ(stars[6].point[2], -0.1e-3);
  EXPECT_EQ(stars[6].normal[2], -1.0);
  EXPECT_EQ(stars[6].p, 3e5);
}

} // namespace
} // namespace shockfrac::coupling
