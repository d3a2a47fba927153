// Built-in cylinder meshes: structured axisymmetric triangles, 1D bars, Gmsh tetrahedra (3d: the
// slice, mirrored across the planes that are not symmetry planes for the half or whole body).
#include "solid/mesh_generation.hpp"

#include "core/error.hpp"
#include "solid/body_placement.hpp"
#include "solid/gmsh_io.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::solid {

Mesh bar_mesh(double length, int n) {
  Mesh m;
  m.geometry = Geometry::one_d;
  m.type = ElementType::bar2;
  for (int i = 0; i <= n; ++i) m.nodes.push_back({length * i / n, 0.0, 0.0});
  for (int i = 0; i < n; ++i) {
    m.connectivity.push_back(static_cast<std::uint32_t>(i));
    m.connectivity.push_back(static_cast<std::uint32_t>(i + 1));
  }
  build_adjacency(m);
  tag_cylinder_faces(m, length, 0.0);
  return m;
}

Mesh axisymmetric_rectangle(double length, double radius, int nx, int nr) {
  Mesh m;
  m.geometry = Geometry::axisymmetric;
  m.type = ElementType::tri3;
  for (int j = 0; j <= nr; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.push_back({length * i / nx, radius * j / nr, 0.0});
  auto id = [nx](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto bl = id(i, j), br = id(i + 1, j), tl = id(i, j + 1), tr = id(i + 1, j + 1);
      const std::array<std::uint32_t, 6> tris =
          (i + j) % 2 == 0 ? std::array<std::uint32_t, 6>{bl, br, tr, bl, tr, tl}
                           : std::array<std::uint32_t, 6>{bl, br, tl, br, tr, tl};
      m.connectivity.insert(m.connectivity.end(), tris.begin(), tris.end());
    }
  reorder_for_locality(m);
  build_adjacency(m);
  tag_cylinder_faces(m, length, radius);
  return m;
}

void tag_cylinder_faces(Mesh& m, double length, double radius) {
  const double tol = 1e-7 * std::max(length, 2.0 * radius);
  const int nf = nodes_per_face(m.type);
  for (auto& f : m.faces) {
    auto all = [&](auto pred) {
      for (int a = 0; a < nf; ++a)
        if (!pred(m.nodes[f.nodes[a]])) return false;
      return true;
    };
    if (all([&](const auto& x) { return std::abs(x[0]) < tol; }))
      f.tag = FaceTag::proximal;
    else if (all([&](const auto& x) { return std::abs(x[0] - length) < tol; }))
      f.tag = FaceTag::distal;
    else if (m.geometry == Geometry::axisymmetric && all([&](const auto& x) { return x[1] < tol; }))
      f.tag = FaceTag::axis;
    else if (m.geometry == Geometry::three_d && m.symmetry.y &&
             all([&](const auto& x) { return std::abs(x[1]) < tol; }))
      f.tag = FaceTag::symmetry_y;
    else if (m.geometry == Geometry::three_d && m.symmetry.z &&
             all([&](const auto& x) { return std::abs(x[2]) < tol; }))
      f.tag = FaceTag::symmetry_z;
    else
      f.tag = FaceTag::lateral;
  }
}

Mesh cylinder_mesh(Geometry geometry, double length, double diameter, double h,
                   SymmetryPlanes symmetry) {
  if (!(length > 0.0) || !(diameter > 0.0) || !(h > 0.0))
    throw InputError(fmt::format("solid.body: length ({} m), diameter ({} m) and h ({} m) must be "
                                 "positive",
                                 length, diameter, h));
  auto cells = [h](double extent, const char* what) {
    const double n = std::max(1.0, std::round(extent / h));
    if (n > 2e6)
      throw InputError(
          fmt::format("solid.h: {} m gives {:.3g} elements along the {}; too many", h, n, what));
    return static_cast<int>(n);
  };
  switch (geometry) {
  case Geometry::one_d:
    return bar_mesh(length, cells(length, "length"));
  case Geometry::axisymmetric:
    return axisymmetric_rectangle(length, 0.5 * diameter, cells(length, "length"),
                                  cells(0.5 * diameter, "radius"));
  case Geometry::three_d: {
    Mesh m = gmsh_cylinder_slice(length, 0.5 * diameter, h);
    if (symmetry == SymmetryPlanes{}) return m;
    for (int axis = 1; axis < 3; ++axis)
      if (!lower_side_is_symmetry(geometry, symmetry, axis)) m = mirrored_across(m, axis);
    m.symmetry = symmetry;
    m.faces.clear();
    m.adjacency.clear();
    reorder_for_locality(m);
    build_adjacency(m);
    tag_cylinder_faces(m, length, 0.5 * diameter);
    return m;
  }
  case Geometry::two_d:
    break;
  }
  throw InputError("solid: the 2d (planar) geometry is not supported; use 1d, axisymmetric or 3d");
}

} // namespace shockfrac::solid
