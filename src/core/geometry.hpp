// The problem's geometry, a runtime value (design.md rule 4): only metrics and sources depend on
// it.
#pragma once

#include <string_view>

namespace shockfrac {

/// 1d: x; 2d: (x, y) planar; axisymmetric: (x, r) about the x axis; 3d: (x, y, z), with the
/// symmetry planes of SymmetryPlanes (default: the 90-degree slice y >= 0, z >= 0).
enum class Geometry { one_d, two_d, axisymmetric, three_d };

/// The symmetry planes of a 3D domain (case key fluid.grid.symmetry): y = 0 and z = 0 both (the
/// 90-degree slice), z = 0 only (the half domain z >= 0) or none (the full domain).
struct SymmetryPlanes {
  bool y = true;
  bool z = true;
  bool operator==(const SymmetryPlanes&) const = default;
  /// Factor from the modelled part of a 3D body or domain to the whole: 2 per plane.
  double factor() const { return (y ? 2.0 : 1.0) * (z ? 2.0 : 1.0); }
};

/// As the case file writes it: "[y, z]", "[z]", "[y]" or "[]".
constexpr std::string_view to_string(SymmetryPlanes s) {
  return s.y ? (s.z ? "[y, z]" : "[y]") : (s.z ? "[z]" : "[]");
}

/// Whether the lower side of `axis` (0, 1, 2: x, y, z) is the axis (axisymmetric r = 0) or a
/// symmetry plane rather than far field.
constexpr bool lower_side_is_symmetry(Geometry g, SymmetryPlanes s, int axis) {
  if (g == Geometry::axisymmetric) return axis == 1;
  if (g == Geometry::three_d) return (axis == 1 && s.y) || (axis == 2 && s.z);
  return false;
}

/// Number of spatial coordinates (1, 2, 2, 3).
constexpr int dimensions(Geometry g) {
  return g == Geometry::one_d ? 1 : (g == Geometry::three_d ? 3 : 2);
}

constexpr std::string_view to_string(Geometry g) {
  switch (g) {
  case Geometry::one_d:
    return "1d";
  case Geometry::two_d:
    return "2d";
  case Geometry::axisymmetric:
    return "axisymmetric";
  case Geometry::three_d:
    return "3d";
  }
  return "?";
}

} // namespace shockfrac
