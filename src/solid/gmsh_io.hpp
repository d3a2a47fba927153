// Solid meshes from and to Gmsh .msh files (format 4.1), through the Gmsh C++ API.
// Physical groups name the boundaries: wetted (or proximal / distal / lateral), symmetry_y and
// symmetry_z (3d), axis (axisymmetric); the body's elements are the top-dimensional ones.
#pragma once

#include "solid/mesh.hpp"

#include <filesystem>

namespace shockfrac::solid {

/// Reads tet4 (3d) or tri3 (axisymmetric, (x, r) in the file's (x, y)) elements from a .msh, or
/// meshes a .geo at element size h (m; the file's own sizes and mesh commands are overridden).
/// A 3d body has a symmetry group for each plane of `symmetry` and none for the others.
/// Negatively oriented elements are reoriented (counted in Mesh::reoriented). InputError when
/// the file cannot be read or meshed, a required group is missing, a boundary face is in no
/// group, a symmetry face is off its plane, or an element is degenerate.
Mesh read_msh(const std::filesystem::path& path, Geometry geometry, double h = 0.0,
              SymmetryPlanes symmetry = {});

/// The bounding box (m) of what a .msh or .geo file holds (a .geo: of its surfaces meshed at 1/40
/// of its size, not its volume), in the body's own frame. InputError when Gmsh cannot open it.
std::array<Vec3, 2> file_bounding_box(const std::filesystem::path& path);

/// True for a Gmsh geometry script (.geo), which read_msh meshes itself.
bool is_geometry_file(const std::filesystem::path& path);

/// Writes nodes, elements and the tagged boundary faces (one physical group per tag in use).
void write_msh(const Mesh& mesh, const std::filesystem::path& path);

/// Generates the 3D 90-degree cylinder slice (tetrahedra) with Gmsh's OpenCASCADE kernel.
Mesh gmsh_cylinder_slice(double length, double radius, double h);

} // namespace shockfrac::solid
