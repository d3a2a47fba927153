// Surface geometry helpers of the coupling's wetted surface.
#include "coupling/moving_surface.hpp"

#include <cmath>

namespace shockfrac::coupling {

Vec3 face_normal(const Surface& s, std::size_t f) {
  if (s.nodes_per_face() == 1) return s.normals[f];
  const auto& n = s.faces[f];
  const Vec3& a = s.x[n[0]];
  const Vec3& b = s.x[n[1]];
  if (s.nodes_per_face() == 2) {
    const double dx = b[0] - a[0], dr = b[1] - a[1];
    const double len = std::hypot(dx, dr);
    return {dr / len, -dx / len, 0.0};
  }
  const Vec3& c = s.x[n[2]];
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 m{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  return {m[0] / len, m[1] / len, m[2] / len};
}

namespace {
Vec3 combine(const std::vector<Vec3>& p, const std::array<std::uint32_t, 3>& n, int k,
             const Vec3& w) {
  Vec3 r{};
  for (int a = 0; a < k; ++a)
    for (int d = 0; d < 3; ++d) r[d] += w[a] * p[n[a]][d];
  return r;
}
} // namespace

Vec3 face_point(const Surface& s, std::size_t f, const Vec3& w) {
  return combine(s.x, s.faces[f], s.nodes_per_face(), w);
}
Vec3 face_velocity(const Surface& s, std::size_t f, const Vec3& w) {
  return combine(s.v, s.faces[f], s.nodes_per_face(), w);
}

double enclosed_volume(const Surface& s) {
  double vol = 0.0;
  if (s.nodes_per_face() == 1) {
    for (std::size_t f = 0; f < s.faces.size(); ++f) vol += s.x[s.faces[f][0]][0] * s.normals[f][0];
    return vol;
  }
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    const auto& n = s.faces[f];
    const Vec3& a = s.x[n[0]];
    const Vec3& b = s.x[n[1]];
    if (s.nodes_per_face() == 2) {
      // Per radian: V = integral r^2 / 2 n_r ds over the closed (x, r) contour with the axis.
      const double dx = b[0] - a[0];
      const double r2 = (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) / 3.0;
      vol += -0.5 * r2 * dx;
    } else {
      const Vec3& c = s.x[n[2]];
      // x n_x dA summed: (1/3)(x_a + x_b + x_c) * (area normal)_x.
      const double nx = 0.5 * ((b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]));
      vol += (a[0] + b[0] + c[0]) / 3.0 * nx;
    }
  }
  return vol;
}

} // namespace shockfrac::coupling
