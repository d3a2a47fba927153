// The star index kept across load transfers (star_index.hpp): reused while every star stays in
// its bin, rebuilt when one leaves it or the stars change; the loads bitwise those of a new index.
#include "coupling/load_transfer.hpp"
#include "coupling/star_index.hpp"

#include <gtest/gtest.h>
#include <random>

namespace shockfrac::coupling {
namespace {

TEST(StarIndexReuse, KeptIndexGivesTheLoadsOfANewOne) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double bin = 0.05;
  std::vector<InterfaceStar> stars;
  for (int s = 0; s < 500; ++s)
    stars.push_back({{u(rng), u(rng), u(rng)}, {1, 0, 0}, 1e5 + 1e6 * u(rng), 1.5e6});
  std::vector<solid::SurfaceFace> faces(200);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    faces[k].normal = {1, 0, 0};
    faces[k].n_gauss = 1;
    faces[k].first_gauss = static_cast<std::uint32_t>(k);
    faces[k].gauss[0].x = {u(rng), u(rng), u(rng)};
  }
  std::unique_ptr<StarIndex> kept;
  const GaussLoads first = gauss_loads(faces, stars, bin, 1e5, kept);
  const StarIndex* built = kept.get();
  EXPECT_EQ(first.p, gauss_loads(faces, stars, bin, 1e5).p);

  // Moved within their bins: the same index object, and the loads of a new one.
  for (auto& s : stars)
    for (int k = 0; k < 3; ++k) {
      const double lo = std::floor(s.point[k] / bin) * bin;
      s.point[k] = lo + (s.point[k] - lo) * 0.5 + 0.25 * bin;
    }
  ASSERT_TRUE(kept->indexes(stars, bin));
  const GaussLoads moved = gauss_loads(faces, stars, bin, 1e5, kept);
  EXPECT_EQ(kept.get(), built);
  EXPECT_EQ(moved.p, gauss_loads(faces, stars, bin, 1e5).p);
  EXPECT_EQ(moved.impedance, gauss_loads(faces, stars, bin, 1e5).impedance);
  EXPECT_NE(moved.p, first.p);

  // One star into the next bin, one star fewer, another bin size: rebuilt.
  auto crossed = stars;
  crossed[7].point[0] += bin;
  EXPECT_FALSE(kept->indexes(crossed, bin));
  EXPECT_FALSE(kept->indexes(std::span(stars).first(stars.size() - 1), bin));
  EXPECT_FALSE(kept->indexes(stars, 2 * bin));
  const GaussLoads after = gauss_loads(faces, crossed, bin, 1e5, kept);
  EXPECT_EQ(after.p, gauss_loads(faces, crossed, bin, 1e5).p);
  EXPECT_TRUE(kept->indexes(crossed, bin));
}

} // namespace
} // namespace shockfrac::coupling
