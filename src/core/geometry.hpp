// The problem's geometry, a runtime value (design.md rule 4): only metrics and sources depend on
// it.
#pragma once

#include <string_view>

namespace shockfrac {

/// 1d: x; 2d: (x, y) planar; axisymmetric: (x, r) about the x axis; 3d: (x, y, z), a 90-degree
/// slice with symmetry planes y = 0 and z = 0.
enum class Geometry { one_d, two_d, axisymmetric, three_d };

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
