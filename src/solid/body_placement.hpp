// Placing a body in the domain (solid.body.offset, solid.body.rotate) and its agreement with the
// domain's symmetry planes (fluid.grid.symmetry), plus the mirror images that complete a slice.
#pragma once

#include "solid/mesh.hpp"
#include "solid/solid_options.hpp"

#include <string_view>

namespace shockfrac::solid {

/// An axis-aligned box (m).
struct Box3 {
  Vec3 lo{}, hi{};
};

/// x' = R x + offset for every node, R the rotation by body.rotate (orientation is kept).
/// OptionError naming solid.body.offset or solid.body.rotate for an axisymmetric body moved off
/// the axis or rotated (only an offset along x keeps it axisymmetric).
void place_body(Mesh& m, const BodyOptions& body);

/// Whether the body's axis stays the lithotripter's (moved along x only, not rotated): the
/// cylinder's closed forms (its shadow a centred disc) hold.
inline bool on_axis(const BodyOptions& b) {
  return b.offset[1] == 0.0 && b.offset[2] == 0.0 && b.rotate.angle == 0.0;
}

/// InputError naming `source` when the 3D body crosses a declared symmetry plane (a node on its
/// negative side) or a face of a symmetry group leaves its plane.
void check_symmetry_planes(const Mesh& m, SymmetryPlanes planes, std::string_view source);

/// The mesh joined to its mirror image across the plane where coordinate `axis` (1: y, 2: z) is
/// 0; nodes on the plane are shared and the mirrored elements reoriented. Faces are left to the
/// caller (build_adjacency and tagging).
Mesh mirrored_across(const Mesh& m, int axis);

/// The nodes' bounding box (m).
Box3 bounding_box(const Mesh& m);

/// The placed body's bounding box (m) from its options, without meshing: the cylinder's exact
/// box, a Gmsh file's own box with its corners placed (an upper bound when rotated); clipped to
/// the declared symmetry planes. Axisymmetric: (x, r, 0).
Box3 body_box(const BodyOptions& body, Geometry geometry);

} // namespace shockfrac::solid
