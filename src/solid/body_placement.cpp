// Body placement: Rodrigues rotation and offset of the nodes, symmetry-plane checks, mirroring.
#include "solid/body_placement.hpp"

#include "core/error.hpp"
#include "solid/gmsh_io.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace shockfrac::solid {
namespace {

// Size of the mesh for tolerances: its largest coordinate magnitude (m).
double extent(const Mesh& m) {
  double size = 0.0;
  for (const auto& x : m.nodes)
    size = std::max({size, std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
  return size;
}

const char* plane_name(int axis) {
  return axis == 1 ? "y" : "z";
}

} // namespace

void place_body(Mesh& m, const BodyOptions& body) {
  if (!body.placed()) return;
  const double angle = body.rotate.angle * std::numbers::pi / 180.0;
  if (m.geometry != Geometry::three_d) {
    if (body.offset[1] != 0.0 || body.offset[2] != 0.0)
      throw OptionError("solid.body.offset",
                        fmt::format("an axisymmetric body moves along x only: expected [dx, 0, "
                                    "0], got [{}, {}, {}] m; off-axis stones need geometry: 3d",
                                    body.offset[0], body.offset[1], body.offset[2]));
    if (angle != 0.0)
      throw OptionError("solid.body.rotate",
                        fmt::format("an axisymmetric body cannot be rotated (angle {} degrees); "
                                    "tilted stones need geometry: 3d",
                                    body.rotate.angle));
  }
  const Vec3& a = body.rotate.axis;
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const Vec3 k{a[0] / n, a[1] / n, a[2] / n};
  const double c = std::cos(angle), s = std::sin(angle);
  for (auto& x : m.nodes) {
    // Rodrigues: x cos + (k x x) sin + k (k . x)(1 - cos).
    const double kx = k[0] * x[0] + k[1] * x[1] + k[2] * x[2];
    const Vec3 cross{k[1] * x[2] - k[2] * x[1], k[2] * x[0] - k[0] * x[2],
                     k[0] * x[1] - k[1] * x[0]};
    Vec3 y{};
    for (int i = 0; i < 3; ++i)
      y[i] = x[i] * c + cross[i] * s + k[i] * kx * (1.0 - c) + body.offset[i];
    x = y;
  }
}

void check_symmetry_planes(const Mesh& m, SymmetryPlanes planes, std::string_view source) {
  if (m.geometry != Geometry::three_d) return;
  const double tol = 1e-7 * extent(m);
  for (int axis = 1; axis < 3; ++axis) {
    if (!lower_side_is_symmetry(Geometry::three_d, planes, axis)) continue;
    for (const auto& x : m.nodes)
      if (x[axis] < -tol)
        throw InputError(fmt::format(
            "{}: the body crosses the symmetry plane {} = 0 (fluid.grid.symmetry): node at ({}, "
            "{}, {}) m; keep it at {} >= 0 (solid.body.offset, solid.body.rotate) or leave {} out "
            "of fluid.grid.symmetry",
            source, plane_name(axis), x[0], x[1], x[2], plane_name(axis), plane_name(axis)));
  }
  const int npf = nodes_per_face(m.type);
  for (const auto& f : m.faces) {
    if (f.tag != FaceTag::symmetry_y && f.tag != FaceTag::symmetry_z) continue;
    const int axis = f.tag == FaceTag::symmetry_z ? 2 : 1;
    for (int i = 0; i < npf; ++i) {
      const auto& x = m.nodes[f.nodes[i]];
      if (std::abs(x[axis]) > tol)
        throw InputError(fmt::format("{}: a face of group '{}' is not on its plane {} = 0 once "
                                     "placed (solid.body.offset, solid.body.rotate): node at ({}, "
                                     "{}, {}) m",
                                     source, to_string(f.tag), plane_name(axis), x[0], x[1], x[2]));
    }
  }
}

Mesh mirrored_across(const Mesh& m, int axis) {
  const double tol = 1e-7 * extent(m);
  Mesh out;
  out.geometry = m.geometry;
  out.type = m.type;
  out.symmetry = m.symmetry;
  out.nodes = m.nodes;
  std::vector<std::uint32_t> image(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (std::abs(m.nodes[i][axis]) <= tol) {
      image[i] = static_cast<std::uint32_t>(i);
      continue;
    }
    auto x = m.nodes[i];
    x[axis] = -x[axis];
    image[i] = static_cast<std::uint32_t>(out.nodes.size());
    out.nodes.push_back(x);
  }
  const int npe = nodes_per_element(m.type);
  out.connectivity = m.connectivity;
  out.connectivity.reserve(2 * m.connectivity.size());
  for (std::size_t e = 0; e < m.elements(); ++e) {
    const std::size_t first = out.connectivity.size();
    for (int a = 0; a < npe; ++a) out.connectivity.push_back(image[m.node(e, a)]);
    std::swap(out.connectivity[first + npe - 2], out.connectivity[first + npe - 1]);
  }
  return out;
}

Box3 body_box(const BodyOptions& body, Geometry geometry) {
  Box3 box;
  if (body.shape == BodyShape::gmsh) {
    const auto file = file_bounding_box(body.file);
    Mesh corners;
    corners.geometry = geometry;
    for (int c = 0; c < 8; ++c)
      corners.nodes.push_back({file[c & 1][0], file[(c >> 1) & 1][1], file[(c >> 2) & 1][2]});
    if (geometry == Geometry::three_d) place_body(corners, body);
    box = bounding_box(corners);
  } else if (geometry != Geometry::three_d) {
    box = {{0.0, 0.0, 0.0}, {body.length, 0.5 * body.diameter, 0.0}};
  } else {
    // The disc of radius R normal to the axis a reaches R sqrt(1 - a_i^2) along coordinate i.
    Mesh ends;
    ends.nodes = {{0.0, 0.0, 0.0}, {body.length, 0.0, 0.0}};
    place_body(ends, body);
    const Vec3 a0 = ends.nodes[0], a1 = ends.nodes[1];
    for (int i = 0; i < 3; ++i) {
      const double ai = (a1[i] - a0[i]) / body.length;
      const double reach = 0.5 * body.diameter * std::sqrt(std::max(0.0, 1.0 - ai * ai));
      box.lo[i] = std::min(a0[i], a1[i]) - reach, box.hi[i] = std::max(a0[i], a1[i]) + reach;
    }
  }
  if (geometry != Geometry::three_d) {
    box.lo[0] += body.offset[0], box.hi[0] += body.offset[0];
    return box;
  }
  for (int axis = 1; axis < 3; ++axis)
    if (lower_side_is_symmetry(geometry, body.symmetry, axis))
      box.lo[axis] = std::max(box.lo[axis], 0.0);
  return box;
}

Box3 bounding_box(const Mesh& m) {
  Box3 b{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  for (const auto& x : m.nodes)
    for (int i = 0; i < 3; ++i)
      b.lo[i] = std::min(b.lo[i], x[i]), b.hi[i] = std::max(b.hi[i], x[i]);
  return b;
}

} // namespace shockfrac::solid
