// The wetted surface as the coupling sees it (physics.md 3.2, 3.3): current node positions and
// velocities and the faces (3D triangles; axisymmetric segments in (x, r)), each ordered so that
// its normal points out of the body. Built from the solid's wetted faces by the run adapters.
#pragma once

#include "core/geometry.hpp"
#include "core/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace shockfrac::coupling {

struct Surface {
  Geometry geometry = Geometry::three_d; // three_d: triangles; axisymmetric (or 2d): segments
  std::vector<Vec3> x;                   // node positions (m); (x, r, 0) in axisymmetry
  std::vector<Vec3> v;                   // node velocities (m/s), same size as x
  std::vector<std::array<std::uint32_t, 3>> faces; // 3 nodes (triangle), 2 (segment), 1 (1D)
  std::vector<Vec3> normals; // 1D only: the outward normal (+-x) of each point face

  int nodes_per_face() const {
    return geometry == Geometry::three_d ? 3 : (geometry == Geometry::one_d ? 1 : 2);
  }
};

/// Unit outward normal of face f (triangle: (b - a) x (c - a); segment a -> b: (dr, -dx)).
Vec3 face_normal(const Surface& s, std::size_t f);

/// Point and velocity at barycentric weights w of face f (w[2] unused for segments).
Vec3 face_point(const Surface& s, std::size_t f, const Vec3& w);
Vec3 face_velocity(const Surface& s, std::size_t f, const Vec3& w);

/// Volume enclosed with the symmetry planes or axis (3D slice: the divergence theorem with
/// x n_x; axisymmetric: per radian, integral of r^2/2 n_r ds). m^3 (per radian in axisymmetry).
double enclosed_volume(const Surface& s);

} // namespace shockfrac::coupling
