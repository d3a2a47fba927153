// Gauss-point loads from the interface stars (physics.md 3.3) against a direct search over all
// stars: the first of the radii 1, 2, 4, 8 bins that holds a star facing the same way (normals
// within 70 degrees), inverse-distance weights over those stars; nothing beyond 8 bins.
#include "coupling/load_transfer.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace shockfrac::coupling {
namespace {

GaussLoads direct_loads(const std::vector<solid::SurfaceFace>& faces,
                        const std::vector<InterfaceStar>& stars, double bin, double p_ref) {
  std::size_t total = 0;
  for (const auto& f : faces) total = std::max<std::size_t>(total, f.first_gauss + f.n_gauss);
  GaussLoads out{std::vector<double>(total, 0.0), std::vector<double>(total, 0.0)};
  for (const auto& f : faces)
    for (int g = 0; g < f.n_gauss; ++g) {
      const Vec3& x = f.gauss[g].x;
      for (int ring = 1; ring <= 8; ring *= 2) {
        double w = 0, p = 0, z = 0;
        for (const auto& s : stars) {
          const double c =
              s.normal[0] * f.normal[0] + s.normal[1] * f.normal[1] + s.normal[2] * f.normal[2];
          const double d2 = std::pow(s.point[0] - x[0], 2) + std::pow(s.point[1] - x[1], 2) +
                            std::pow(s.point[2] - x[2], 2);
          if (c < 0.34 || d2 > std::pow(ring * bin, 2)) continue;
          const double wi = 1 / (d2 + 1e-6 * bin * bin);
          w += wi, p += wi * s.p, z += wi * s.impedance;
        }
        if (w > 0) {
          out.p[f.first_gauss + g] = p / w - p_ref;
          out.impedance[f.first_gauss + g] = z / w;
          break;
        }
      }
    }
  return out;
}

Vec3 unit(Vec3 v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

// Stars on a sphere of radius 1 (outward normals); faces with Gauss points at distances up to
// 12 bins from it, with their normals or turned away, in 3D and in the plane z = 0.
void check_against_direct(bool planar) {
  std::mt19937 rng(planar ? 7 : 11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double bin = 0.05;
  auto on_sphere = [&]() {
    Vec3 d{u(rng), u(rng), planar ? 0.0 : u(rng)};
    return unit(d);
  };
  std::vector<InterfaceStar> stars;
  for (int s = 0; s < (planar ? 400 : 3000); ++s) {
    const Vec3 n = on_sphere();
    stars.push_back({n, n, 1e5 + 1e7 * (1 + n[0]), 1.5e6 * (1 + 0.1 * n[1])});
  }
  std::vector<solid::SurfaceFace> faces;
  std::uint32_t next = 0;
  int far = 0, ring4 = 0;
  for (int k = 0; k < 600; ++k) {
    solid::SurfaceFace f;
    const Vec3 n = on_sphere();
    const double r = 1.0 + 12 * bin * std::abs(u(rng)); // up to 12 bins outside the sphere
    f.normal = u(rng) > -0.6 ? n : Vec3{-n[0], -n[1], -n[2]};
    f.n_gauss = 2;
    f.first_gauss = next;
    next += 2;
    for (int g = 0; g < 2; ++g) {
      const double off = g * 0.5 * bin;
      f.gauss[g].x = {r * n[0] + off, r * n[1], r * n[2]};
    }
    faces.push_back(f);
    far += r > 1 + 8.5 * bin;
    ring4 += r > 1 + 2.5 * bin && r < 1 + 7.5 * bin;
  }
  ASSERT_GT(far, 50);
  ASSERT_GT(ring4, 100);
  const GaussLoads got = gauss_loads(faces, stars, bin, 1e5);
  const GaussLoads want = direct_loads(faces, stars, bin, 1e5);
  ASSERT_EQ(got.p.size(), want.p.size());
  int loaded = 0, empty = 0;
  for (std::size_t g = 0; g < want.p.size(); ++g) {
    EXPECT_NEAR(got.p[g], want.p[g], 1e-9 * 2e7) << g;
    EXPECT_NEAR(got.impedance[g], want.impedance[g], 1e-9 * 1.5e6) << g;
    (want.impedance[g] > 0 ? loaded : empty) += 1;
  }
  EXPECT_GT(loaded, 600); // both outcomes occur
  EXPECT_GT(empty, 100);
}

TEST(LoadTransfer, MatchesADirectSearchIn3D) {
  check_against_direct(false);
}

TEST(LoadTransfer, MatchesADirectSearchInThePlane) {
  check_against_direct(true);
}

} // namespace
} // namespace shockfrac::coupling
