// Built-in meshes of the cylinder body (physics.md 2.1): length L along x from x = 0, diameter d,
// target element size h. Faces are tagged proximal (x = 0), distal (x = L), lateral (r = d/2),
// axis (r = 0), symmetry_y (y = 0) and symmetry_z (z = 0).
#pragma once

#include "solid/mesh.hpp"

namespace shockfrac::solid {

/// 1d: bar2 elements (uniaxial strain, unit cross-section); axisymmetric: the (x, r) rectangle
/// [0, L] x [0, d/2] in structured tri3 with alternating diagonals (union jack); 3d: the 90-degree
/// slice y >= 0, z >= 0 in tet4 through the Gmsh C++ API, mirrored across y = 0 and/or z = 0 where
/// `symmetry` has no plane (the half z >= 0, or the whole body). InputError for non-positive sizes.
Mesh cylinder_mesh(Geometry geometry, double length, double diameter, double h,
                   SymmetryPlanes symmetry = {});

/// The axisymmetric rectangle with nx by nr cells (2 triangles each).
Mesh axisymmetric_rectangle(double length, double radius, int nx, int nr);

/// The 1D bar with n elements on [0, length].
Mesh bar_mesh(double length, int n);

/// Retags every boundary face of a cylinder-shaped body from its coordinates (see above; symmetry
/// faces only on the planes of m.symmetry).
void tag_cylinder_faces(Mesh& m, double length, double radius);

} // namespace shockfrac::solid
