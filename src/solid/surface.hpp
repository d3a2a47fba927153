// The wetted surface (physics.md 1.4, 3.3): boundary faces of the intact elements, minus symmetry
// planes and the axis, plus faces opened by erosion that connect to the exterior fluid; and the
// consistent nodal forces of a pressure given at the faces' Gauss points.
#pragma once

#include "solid/elements.hpp"
#include "solid/mesh.hpp"

#include <span>
#include <vector>

namespace shockfrac::solid {

/// A Gauss point of a face: reference position (m), weight (m^2; axisymmetric: includes 2 pi r,
/// full revolution) and the face's shape functions there.
struct GaussPoint {
  Vec3 x{};
  double weight = 0.0;
  std::array<double, 3> shape{};
};

/// A wetted face: 3 nodes (tet4), 2 (axisymmetric segment) or 1 (1D). Its pressures are
/// p[first_gauss + g], g < n_gauss, in the span given to the load interface.
struct SurfaceFace {
  std::array<std::uint32_t, 3> nodes{};
  int n_nodes = 0;
  Vec3 normal{}; // outward unit normal in the reference configuration ((x, r, 0) in axisymmetry)
  double area = 0.0; // m^2 (axisymmetric: revolved; 1D: unit cross-section)
  std::array<GaussPoint, 3> gauss{};
  int n_gauss = 0;
  std::uint32_t first_gauss = 0;
  std::uint32_t element = 0; // the intact element it bounds
  std::uint8_t local = 0;    // its local face index
  FaceTag tag = FaceTag::wetted;
};

/// Face geometry and Gauss rule (triangles: 3 points, degree 2; segments: 2-point Gauss-Legendre
/// on the r-weighted integrand, exact for linear pressure; 1D: 1 point).
SurfaceFace make_face(const Mesh& m, std::uint32_t element, int local, FaceTag tag);

/// For each element: 1 if eroded and connected to the exterior through eroded elements and a
/// wetted boundary face (flood fill from the far field, through faces).
std::vector<std::uint8_t> exterior_eroded(const Mesh& m, std::span<const std::uint8_t> eroded);

/// The wetted surface of the intact elements (eroded[e] != 0: eroded), Gauss points numbered in
/// face order.
std::vector<SurfaceFace> wetted_surface(const Mesh& m, std::span<const std::uint8_t> eroded);

/// Adds the consistent nodal forces of the traction -p n (N) to f (components(type) per node):
/// f_a += -sum_g p_g w_g N_a(g) n.
void add_pressure_forces(std::span<const SurfaceFace> faces, std::span<const double> p,
                         int components, std::span<double> f);

} // namespace shockfrac::solid
