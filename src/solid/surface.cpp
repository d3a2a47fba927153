// Wetted-surface construction (with the exterior flood fill) and consistent pressure loads.
#include "solid/surface.hpp"

#include <cmath>
#include <numbers>

namespace shockfrac::solid {

SurfaceFace make_face(const Mesh& m, std::uint32_t element, int local, FaceTag tag) {
  SurfaceFace f;
  f.nodes = element_face(m, element, local);
  f.element = element;
  f.local = static_cast<std::uint8_t>(local);
  f.tag = tag;
  f.n_nodes = nodes_per_face(m.type);
  const auto& x = m.nodes;
  switch (m.type) {
  case ElementType::bar2: {
    f.normal = {local == 0 ? -1.0 : 1.0, 0.0, 0.0};
    f.area = 1.0;
    f.n_gauss = 1;
    f.gauss[0] = {x[f.nodes[0]], 1.0, {1.0, 0.0, 0.0}};
    break;
  }
  case ElementType::tri3: {
    const auto& a = x[f.nodes[0]];
    const auto& b = x[f.nodes[1]];
    const double dx = b[0] - a[0], dr = b[1] - a[1], len = std::hypot(dx, dr);
    f.normal = {dr / len, -dx / len, 0.0};
    f.n_gauss = 2;
    f.area = 0.0;
    for (int g = 0; g < 2; ++g) {
      const double xi = 0.5 * (1.0 + (g == 0 ? -1.0 : 1.0) / std::sqrt(3.0));
      const Vec3 p{a[0] + xi * dx, a[1] + xi * dr, 0.0};
      const double w = 0.5 * len * 2.0 * std::numbers::pi * p[1];
      f.gauss[g] = {p, w, {1.0 - xi, xi, 0.0}};
      f.area += w;
    }
    break;
  }
  case ElementType::tet4: {
    const auto& a = x[f.nodes[0]];
    const auto& b = x[f.nodes[1]];
    const auto& c = x[f.nodes[2]];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    f.normal = {n[0] / len, n[1] / len, n[2] / len};
    f.area = 0.5 * len;
    f.n_gauss = 3;
    for (int g = 0; g < 3; ++g) {
      std::array<double, 3> N{1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0};
      N[g] = 2.0 / 3.0;
      Vec3 p{};
      for (int k = 0; k < 3; ++k) p[k] = N[0] * a[k] + N[1] * b[k] + N[2] * c[k];
      f.gauss[g] = {p, f.area / 3.0, N};
    }
    break;
  }
  }
  return f;
}

std::vector<std::uint8_t> exterior_eroded(const Mesh& m, std::span<const std::uint8_t> eroded) {
  const int nf = faces_per_element(m.type);
  const std::size_t ne = m.elements();
  std::vector<std::uint8_t> outside(ne, 0);
  std::vector<std::uint32_t> stack;
  for (std::size_t e = 0; e < ne; ++e) {
    if (!eroded[e]) continue;
    for (int f = 0; f < nf; ++f) {
      const auto nb = m.adjacency[e * nf + f];
      if (nb < 0 && is_wetted(m.faces[-1 - nb].tag)) {
        outside[e] = 1;
        stack.push_back(static_cast<std::uint32_t>(e));
        break;
      }
    }
  }
  while (!stack.empty()) {
    const auto e = stack.back();
    stack.pop_back();
    for (int f = 0; f < nf; ++f) {
      const auto nb = m.adjacency[e * nf + f];
      if (nb >= 0 && eroded[nb] && !outside[nb]) {
        outside[nb] = 1;
        stack.push_back(static_cast<std::uint32_t>(nb));
      }
    }
  }
  return outside;
}

std::vector<SurfaceFace> wetted_surface(const Mesh& m, std::span<const std::uint8_t> eroded) {
  const int nf = faces_per_element(m.type);
  const auto outside = exterior_eroded(m, eroded);
  std::vector<SurfaceFace> faces;
  std::uint32_t next_gauss = 0;
  for (std::size_t e = 0; e < m.elements(); ++e) {
    if (eroded[e]) continue;
    for (int f = 0; f < nf; ++f) {
      const auto nb = m.adjacency[e * nf + f];
      FaceTag tag;
      if (nb < 0) {
        tag = m.faces[-1 - nb].tag;
        if (!is_wetted(tag)) continue;
      } else if (eroded[nb] && outside[nb]) {
        tag = FaceTag::exposed;
      } else {
        continue;
      }
      faces.push_back(make_face(m, static_cast<std::uint32_t>(e), f, tag));
      faces.back().first_gauss = next_gauss;
      next_gauss += faces.back().n_gauss;
    }
  }
  return faces;
}

void add_pressure_forces(std::span<const SurfaceFace> faces, std::span<const double> p,
                         int components, std::span<double> f) {
  for (const auto& face : faces)
    for (int g = 0; g < face.n_gauss; ++g) {
      const auto& gp = face.gauss[g];
      const double pw = p[face.first_gauss + g] * gp.weight;
      if (pw == 0.0) continue;
      for (int a = 0; a < face.n_nodes; ++a)
        for (int k = 0; k < components; ++k)
          f[face.nodes[a] * components + k] -= pw * gp.shape[a] * face.normal[k];
    }
}

} // namespace shockfrac::solid
