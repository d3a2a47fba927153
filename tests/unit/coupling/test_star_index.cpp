// StarIndex: a ring query visits exactly the stars whose bins lie within the ring of the point's
// bin, each once, bin by bin in index order; the coarse cells hold every star within max_ring bins;
// planar sets skip z.
#include "coupling/star_index.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace shockfrac::coupling {
namespace {

std::vector<InterfaceStar> random_stars(int n, bool planar, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2e-3, 2e-3);
  std::vector<InterfaceStar> stars;
  for (int s = 0; s < n; ++s)
    stars.push_back({{u(rng), u(rng), planar ? 0.0 : u(rng)}, {1, 0, 0}, 1e5, 1.5e6});
  return stars;
}

// Whether star s's bin lies within `ring` bins of x's along every axis (z too unless planar).
bool in_ring(const Vec3& star, const Vec3& x, int ring, double bin, bool planar) {
  for (int k = 0; k < (planar ? 2 : 3); ++k)
    if (std::abs(std::floor(star[k] / bin) - std::floor(x[k] / bin)) > ring) return false;
  return true;
}

TEST(StarIndex, RingsVisitTheStarsOfTheirBinsOnce) {
  const double bin = 0.15e-3;
  std::mt19937 rng(7);
  for (bool planar : {false, true}) {
    const auto stars = random_stars(400, planar, rng);
    const StarIndex index(stars, bin);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec3 x = random_stars(1, planar, rng)[0].point;
      for (int ring : {1, 2}) {
        std::vector<std::uint32_t> visited;
        index.for_each_in_ring(x, ring, [&](std::uint32_t s) { visited.push_back(s); });
        // Bin by bin, x fastest, z slowest; each bin's stars in index order (the order of the
        // load's sums).
        std::vector<std::uint32_t> expected;
        const int zring = planar ? 0 : ring;
        auto bin_of = [&](const Vec3& p, int k) { return std::int64_t(std::floor(p[k] / bin)); };
        for (int dz = -zring; dz <= zring; ++dz)
          for (int dy = -ring; dy <= ring; ++dy)
            for (int dx = -ring; dx <= ring; ++dx)
              for (std::uint32_t s = 0; s < stars.size(); ++s)
                if (bin_of(stars[s].point, 0) == bin_of(x, 0) + dx &&
                    bin_of(stars[s].point, 1) == bin_of(x, 1) + dy &&
                    bin_of(stars[s].point, 2) == bin_of(x, 2) + dz)
                  expected.push_back(s);
        EXPECT_EQ(visited, expected) << "planar " << planar << ", ring " << ring;
        std::sort(expected.begin(), expected.end());
        std::vector<std::uint32_t> in_rings;
        for (std::uint32_t s = 0; s < stars.size(); ++s)
          if (in_ring(stars[s].point, x, ring, bin, planar)) in_rings.push_back(s);
        EXPECT_EQ(expected, in_rings);
      }
      std::vector<std::uint32_t> coarse;
      index.for_each_in_coarse_cells(x, [&](std::uint32_t s) { coarse.push_back(s); });
      for (std::uint32_t s = 0; s < stars.size(); ++s) {
        if (in_ring(stars[s].point, x, StarIndex::max_ring, bin, planar)) {
          EXPECT_NE(std::find(coarse.begin(), coarse.end(), s), coarse.end());
        }
      }
      EXPECT_EQ(index.any_near(x), !coarse.empty());
    }
  }
}

TEST(StarIndex, NothingNearFarAway) {
  const std::vector<InterfaceStar> stars{{{0, 0, 0}, {1, 0, 0}, 1e5, 1.5e6}};
  const StarIndex index(stars, 1e-4);
  EXPECT_TRUE(index.any_near({5e-4, 0, 0}));
  EXPECT_FALSE(index.any_near({1e-2, 0, 0})); // 100 bins off: beyond the coarse cells
}

} // namespace
} // namespace shockfrac::coupling
