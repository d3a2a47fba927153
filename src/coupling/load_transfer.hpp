// Load transfer (physics.md 3.3): the fluid pressure at the Gauss points of every wetted face,
// from the star states of the one-sided Riemann problems of the nearby interface faces (the
// pressure the wall actually feels, which carries the transmitted stress), averaged with
// inverse-distance weights over the crossings facing the same way (normals within 70 degrees).
#pragma once

#include "coupling/coupling_options.hpp"
#include "coupling/intersector.hpp"
#include "fluid/fluid_solver.hpp"
#include "solid/surface.hpp"

#include <memory>
#include <span>
#include <vector>

namespace shockfrac::coupling {

class StarIndex;

/// Star pressure p* (Pa, absolute) at a crossing, with its point and outward normal, and the
/// acoustic impedance rho* c* (kg/(m^2 s)) of the star state: dp*/du_wall to first order, the
/// response of the load to the wall's own velocity.
struct InterfaceStar {
  Vec3 point{};
  Vec3 normal{};
  double p = 0.0;
  double impedance = 0.0;
};

/// The stars of every matched interface face from the fluid's current cell states, with the wall
/// velocity taken from `motion` (same faces as the intersector's last search) at each hit; the
/// second order solves for the crossing state, as the flux does (fluid_solid_riemann.hpp).
std::vector<InterfaceStar> interface_stars(const Intersector& x, const fluid::FluidSolver& fluid,
                                           const Surface& motion, InterfaceOrder order);

/// Pressure (Pa, minus `p_reference`) and impedance (kg/(m^2 s)) at every Gauss point of
/// `faces`, in face order (face.first_gauss + g); 0 where no star is near.
struct GaussLoads {
  std::vector<double> p;
  std::vector<double> impedance;
};
/// `bin` (m): the search radius step, about the fluid cell size.
GaussLoads gauss_loads(std::span<const solid::SurfaceFace> faces,
                       std::span<const InterfaceStar> stars, double bin, double p_reference);
/// The same, with the stars' index kept in `index` from the last call and rebuilt only when a
/// star changed bin (star_index.hpp).
GaussLoads gauss_loads(std::span<const solid::SurfaceFace> faces,
                       std::span<const InterfaceStar> stars, double bin, double p_reference,
                       std::unique_ptr<StarIndex>& index);

} // namespace shockfrac::coupling
