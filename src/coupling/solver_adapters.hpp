// Views of the two solvers in the coupling's terms: the fluid grid as a Lattice, the solid's
// wetted faces (at given displacements and velocities) as a Surface, and the fluid::
// InterfaceFluxes implementation that adds the FIVER fluxes of every interface face.
#pragma once

#include "coupling/fluid_solid_riemann.hpp"
#include "coupling/intersector.hpp"
#include "fluid/grid.hpp"
#include "fluid/interface_fluxes.hpp"
#include "solid/solid_model.hpp"

#include <optional>
#include <span>

namespace shockfrac::coupling {

/// Interior cell centres of the grid, storage-indexed like the fluid's fields. A distributed
/// run's box (`box`): the box's cells plus the ghost layers on its cut sides (the stencil's
/// margin), placed in the whole grid (Lattice::first, global_centre, own_lo, own_hi).
Lattice make_lattice(const fluid::Grid& grid, bool box = false);

/// The wetted surface at displacements u and velocities v (components() per solid node).
/// Surface node k is solid node node_of[k].
struct SolidSurface {
  Surface surface;
  std::vector<std::uint32_t> node_of;
};
SolidSurface make_surface(const solid::SolidModel& solid, std::span<const double> u,
                          std::span<const double> v);
/// The faces and node numbering (first appearance) of make_surface for wetted faces `faces` of
/// a solid of geometry `solid_geometry`, node positions and velocities zero.
SolidSurface surface_of(std::span<const solid::SurfaceFace> faces, Geometry solid_geometry);
/// Moves `s` (made by make_surface from the same wetted faces) to u and v: the values a new
/// make_surface would give, without rebuilding the faces and the node numbering.
void move_surface(const solid::SolidModel& solid, std::span<const double> u,
                  std::span<const double> v, SolidSurface& s);

/// The crossed face of an interface face seen from its fluid cell: the wall's normal and normal
/// velocity (of the solid velocity `v` at the crossing), theta, the face direction and whether
/// the cell is a corner (the intersector's corner_faces(); wall_corners.hpp).
inline CrossedFace crossed_face(const InterfaceCrossing& f, const Vec3& v, bool corner) {
  CrossedFace cf;
  cf.corner = corner;
  cf.n_wall = f.hit.normal;
  cf.u_wall = v[0] * f.hit.normal[0] + v[1] * f.hit.normal[1] + v[2] * f.hit.normal[2];
  cf.theta = f.theta;
  cf.e_face[f.axis] = double(f.side);
  return cf;
}

/// The states of cells k = i - side e_axis and k2 = i - 2 side e_axis behind an interface face's
/// fluid cell i on its edge line, into `face` (fluid_solid_riemann.hpp), where they are interior
/// fluid cells of the whole grid (a box's ghosts on a cut side too; k2 only with k).
/// `state_of(cell)` gives a cell's primitive state.
template <class StateOf>
void add_cells_behind(const fluid::Grid& grid, std::span<const std::uint8_t> active,
                      const InterfaceCrossing& f, StateOf state_of, CrossedFace& face) {
  const std::ptrdiff_t step = -std::ptrdiff_t(f.side) * grid.strides()[f.axis];
  const std::size_t k = std::size_t(std::ptrdiff_t(f.fluid_cell) + step);
  if (!grid.is_global_interior(k) || !active[k]) return;
  face.behind = state_of(k);
  const std::size_t k2 = std::size_t(std::ptrdiff_t(k) + step);
  if (grid.is_global_interior(k2) && active[k2]) face.two_behind = state_of(k2);
}

/// The FIVER fluxes (physics.md 3.2) of the intersector's interface faces, added every RK stage.
class FiverFluxes final : public fluid::InterfaceFluxes {
public:
  FiverFluxes(const Intersector& intersector, InterfaceOrder order)
      : x_(intersector), order_(order) {}
  void add_fluxes(const fluid::FluidState& state, double t_stage,
                  fluid::Residual& residual) override;
  std::size_t faces_done() const { return faces_done_; }
  /// Face-stages where the cavitation cut-off acted (physics.md 6.3): the wall star pressure held
  /// at p_min, or a second-order W_mid below p_min replaced by W*.
  std::size_t star_clips() const { return star_clips_; }
  /// Checkpoint (physics.md 6.6): the two counters. Saved or restored
  /// through `io` (core::StateSaver or StateLoader; defined in coupling_state.cpp).
  template <class Io, class Self>
  static void visit_state(Io& io, Self& self);

private:
  const Intersector& x_;
  InterfaceOrder order_;
  std::size_t faces_done_ = 0, star_clips_ = 0;
};

} // namespace shockfrac::coupling
