// Test bodies for the coupling tests: triangulated 3D slices (y, z >= 0) and (x, r) contours of
// a cylinder and a sphere, with outward-ordered faces, and stretched cell-centre lattices.
#pragma once

#include "coupling/intersector.hpp"
#include "coupling/moving_surface.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace shockfrac::coupling::test {

/// Cell centres of a grid uniform (h) on [lo, hi], stretched by `ratio` for `extra` cells on each
/// side.
inline std::vector<double> stretched_centres(double lo, double hi, double h, int extra,
                                             double ratio) {
  std::vector<double> nodes;
  const int n = int(std::ceil((hi - lo) / h - 1e-9));
  const double hu = (hi - lo) / n;
  std::vector<double> left;
  double w = hu, x = lo;
  for (int i = 0; i < extra; ++i) {
    w *= ratio;
    x -= w;
    left.push_back(x);
  }
  nodes.assign(left.rbegin(), left.rend());
  for (int i = 0; i <= n; ++i) nodes.push_back(lo + i * hu);
  w = hu;
  x = hi;
  for (int i = 0; i < extra; ++i) {
    w *= ratio;
    x += w;
    nodes.push_back(x);
  }
  std::vector<double> c;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) c.push_back(0.5 * (nodes[i] + nodes[i + 1]));
  return c;
}

/// Centres of a grid starting exactly at 0 (an axis or symmetry plane): uniform h up to hi, then
/// stretched.
inline std::vector<double> half_centres(double hi, double h, int extra, double ratio) {
  std::vector<double> c = stretched_centres(0.0, hi, h, extra, ratio);
  std::vector<double> out;
  for (double v : c)
    if (v > 0.0) out.push_back(v);
  return out;
}

/// Adds a triangle, flipped if needed so that its normal points away from `inside`.
inline void add_tri(Surface& s, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                    const Vec3& inside) {
  const Vec3 &p = s.x[a], &q = s.x[b], &r = s.x[c];
  const Vec3 u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
  const Vec3 n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (area2 < 1e-30) return;
  const Vec3 g{(p[0] + q[0] + r[0]) / 3 - inside[0], (p[1] + q[1] + r[1]) / 3 - inside[1],
               (p[2] + q[2] + r[2]) / 3 - inside[2]};
  if (n[0] * g[0] + n[1] * g[1] + n[2] * g[2] < 0)
    s.faces.push_back({a, c, b});
  else
    s.faces.push_back({a, b, c});
}

/// Quarter cylinder x in [0, L], radius R, y, z >= 0: lateral surface and the two caps.
inline Surface cylinder_slice(double L, double R, int nx, int nphi, int nr) {
  Surface s;
  s.geometry = Geometry::three_d;
  const double pi2 = 0.5 * std::numbers::pi;
  auto node = [&](double x, double y, double z) {
    s.x.push_back({x, y, z});
    return std::uint32_t(s.x.size() - 1);
  };
  std::vector<std::uint32_t> lat((nx + 1) * (nphi + 1));
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= nphi; ++j)
      lat[i * (nphi + 1) + j] =
          node(L * i / nx, R * std::cos(pi2 * j / nphi), R * std::sin(pi2 * j / nphi));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nphi; ++j) {
      const auto a = lat[i * (nphi + 1) + j], b = lat[(i + 1) * (nphi + 1) + j];
      const auto c = lat[(i + 1) * (nphi + 1) + j + 1], d = lat[i * (nphi + 1) + j + 1];
      const double x = L * (i + 0.5) / nx;
      add_tri(s, a, b, c, {x, 0, 0});
      add_tri(s, a, c, d, {x, 0, 0});
    }
  for (int end = 0; end < 2; ++end) {
    const double x = end * L;
    const Vec3 inside{end ? L - 1.0 : 1.0, 0, 0};
    // Rings of the quarter disc; ring m has nodes at radius R m / nr sharing the lateral nodes.
    std::vector<std::vector<std::uint32_t>> ring(nr + 1);
    ring[0] = {node(x, 0, 0)};
    for (int m = 1; m <= nr; ++m) {
      const int k = m == nr ? nphi : std::max(1, nphi * m / nr);
      for (int j = 0; j <= k; ++j) {
        if (m == nr)
          ring[m].push_back(lat[(end ? nx : 0) * (nphi + 1) + j]);
        else
          ring[m].push_back(
              node(x, R * m / nr * std::cos(pi2 * j / k), R * m / nr * std::sin(pi2 * j / k)));
      }
    }
    for (int m = 1; m <= nr; ++m) {
      // Merge the two rings by angle.
      const auto& in = ring[m - 1];
      const auto& out = ring[m];
      std::size_t i = 0, o = 0;
      auto ang = [&](std::uint32_t p) { return std::atan2(s.x[p][2], s.x[p][1]); };
      while (i + 1 < in.size() || o + 1 < out.size()) {
        const bool adv_out =
            i + 1 >= in.size() || (o + 1 < out.size() && ang(out[o + 1]) <= ang(in[i + 1]));
        if (adv_out) {
          add_tri(s, in[i], out[o], out[o + 1], inside);
          ++o;
        } else {
          add_tri(s, in[i], out[o], in[i + 1], inside);
          ++i;
        }
      }
    }
  }
  s.v.assign(s.x.size(), Vec3{});
  return s;
}

/// Sphere of radius R at the origin, y, z >= 0 (latitude-longitude triangulation).
inline Surface sphere_slice(double R, int ntheta, int nphi) {
  Surface s;
  s.geometry = Geometry::three_d;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= ntheta; ++i)
    for (int j = 0; j <= nphi; ++j) {
      const double t = pi * i / ntheta, p = 0.5 * pi * j / nphi;
      s.x.push_back(
          {R * std::cos(t), R * std::sin(t) * std::cos(p), R * std::sin(t) * std::sin(p)});
    }
  auto id = [&](int i, int j) { return std::uint32_t(i * (nphi + 1) + j); };
  for (int i = 0; i < ntheta; ++i)
    for (int j = 0; j < nphi; ++j) {
      add_tri(s, id(i, j), id(i + 1, j), id(i + 1, j + 1), {0, 0, 0});
      add_tri(s, id(i, j), id(i + 1, j + 1), id(i, j + 1), {0, 0, 0});
    }
  s.v.assign(s.x.size(), Vec3{});
  return s;
}

/// (x, r) contour of the cylinder [0, L] x [0, R] without the axis: (L,0)->(L,R)->(0,R)->(0,0).
inline Surface cylinder_contour(double L, double R, int nx, int nr) {
  Surface s;
  s.geometry = Geometry::axisymmetric;
  for (int m = 0; m <= nr; ++m) s.x.push_back({L, R * m / nr, 0});
  for (int i = nx - 1; i >= 0; --i) s.x.push_back({L * i / nx, R, 0});
  for (int m = nr - 1; m >= 0; --m) s.x.push_back({0, R * m / nr, 0});
  for (std::uint32_t k = 0; k + 1 < s.x.size(); ++k) s.faces.push_back({k, k + 1, 0});
  s.v.assign(s.x.size(), Vec3{});
  return s;
}

/// (x, r) half circle of radius R at the origin, counter-clockwise from (R, 0) to (-R, 0).
inline Surface circle_contour(double R, int n) {
  Surface s;
  s.geometry = Geometry::axisymmetric;
  for (int k = 0; k <= n; ++k) {
    const double t = std::numbers::pi * k / n;
    s.x.push_back({R * std::cos(t), k == n || k == 0 ? 0.0 : R * std::sin(t), 0});
  }
  for (std::uint32_t k = 0; k < std::uint32_t(n); ++k) s.faces.push_back({k, k + 1, 0});
  s.v.assign(s.x.size(), Vec3{});
  return s;
}

} // namespace shockfrac::coupling::test
