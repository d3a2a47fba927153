// Solid meshes: nodes, elements (bar2, tri3 axisymmetric, tet4) and tagged boundary faces, plus the
// face adjacency the erosion and wetted-surface logic need (physics.md 1.4, 3.3, 3.4).
#pragma once

#include "core/geometry.hpp"
#include "core/vec3.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace shockfrac::solid {

/// bar2: 1D uniaxial strain (unit cross-section); tri3: axisymmetric (x, r); tet4: 3D.
enum class ElementType : std::uint8_t { bar2, tri3, tet4 };

/// Boundary tags. wetted, proximal, distal, lateral and exposed (opened by erosion) are loaded by
/// the fluid; symmetry_y (y = 0), symmetry_z (z = 0) and axis (r = 0) are not.
enum class FaceTag : std::uint8_t {
  wetted,
  proximal,
  distal,
  lateral,
  exposed,
  symmetry_y,
  symmetry_z,
  axis
};

std::string_view to_string(FaceTag t);
std::optional<FaceTag> parse_face_tag(std::string_view name);
constexpr bool is_wetted(FaceTag t) {
  return t <= FaceTag::exposed;
}

constexpr int nodes_per_element(ElementType t) {
  return t == ElementType::bar2 ? 2 : (t == ElementType::tri3 ? 3 : 4);
}
constexpr int faces_per_element(ElementType t) {
  return nodes_per_element(t);
}
constexpr int nodes_per_face(ElementType t) {
  return nodes_per_element(t) - 1;
}
/// Displacement components per node: 1 (bar2), 2 (x, r) or 3.
constexpr int components(ElementType t) {
  return t == ElementType::bar2 ? 1 : (t == ElementType::tri3 ? 2 : 3);
}

/// A boundary face: its nodes ordered so that the normal points out of `element`.
struct BoundaryFace {
  std::array<std::uint32_t, 3> nodes{}; // nodes_per_face used
  std::uint32_t element = 0;
  std::uint8_t local = 0; // local face index in the element
  FaceTag tag = FaceTag::wetted;
};

struct Mesh {
  Geometry geometry = Geometry::three_d;
  ElementType type = ElementType::tet4;
  std::vector<std::array<double, 3>> nodes; // m; axisymmetric: (x, r, 0); 1D: (x, 0, 0)
  std::vector<std::uint32_t> connectivity;  // nodes_per_element(type) per element
  std::vector<BoundaryFace> faces;          // every boundary face, tagged
  /// Per element and local face: the neighbour element (>= 0) or -(1 + index into `faces`).
  std::vector<std::int32_t> adjacency;
  std::size_t reoriented = 0; // elements read negatively oriented and reoriented (Gmsh files)
  SymmetryPlanes symmetry{};  // 3d: the planes the body is cut on (its mirror images complete it)

  std::size_t elements() const { return connectivity.size() / nodes_per_element(type); }
  std::uint32_t node(std::size_t e, int a) const {
    return connectivity[e * nodes_per_element(type) + a];
  }
};

/// Nodes of local face `f` of element `e`, ordered for an outward normal (tet: face f is opposite
/// node f; tri3: edge f goes from node f to node f+1; bar2: face f is node f).
std::array<std::uint32_t, 3> element_face(const Mesh& m, std::size_t e, int f);

/// Signed measure of element e (tet: volume, tri3: planar area in (x, r), bar2: length). Positive
/// for a valid element.
double signed_measure(const Mesh& m, std::size_t e);

/// Element quality in (0, 1]: the mean ratio, 1 for the regular simplex (bar2: 1).
double element_quality(const Mesh& m, std::size_t e);

/// Fills `adjacency` and `faces` (all tagged wetted; callers retag) from the connectivity.
/// InputError for a non-manifold face (shared by more than two elements).
void build_adjacency(Mesh& m);

/// Renumbers nodes and elements along a Morton curve for cache locality. Call before
/// build_adjacency; returns the new index of every old node.
std::vector<std::uint32_t> reorder_for_locality(Mesh& m);

/// InputError if an element is inverted or degenerate (names the element and its measure).
void check_elements(const Mesh& m, std::string_view source);

/// Measure (area or revolved area, full revolution) of a face from its node list (m^2; 1D: 1).
double face_area(const Mesh& m, const std::array<std::uint32_t, 3>& face_nodes);

} // namespace shockfrac::solid
