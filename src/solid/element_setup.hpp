// Per-element-type setup (physics.md 3.4): what the solid model precomputes of one element of
// each type from its geometry: lumped nodal masses, volume, stability bound and size.
#pragma once

#include "solid/elements.hpp"

#include <array>

namespace shockfrac::solid {

struct ElementSetup {
  std::array<double, 4> nodal_mass{}; // kg, lumped, per element node (nodes_per_element used)
  double volume = 0.0;                // m^3 of the modelled part (tri3: the full revolution)
  double omega2 = 0.0;                // 1/s^2, the element's highest mode (dt <= 2 / omega)
  double size = 0.0;                  // m, smallest altitude (1 / max |grad N_a|); bar2: length
};

/// tet4 (lambda, mu: Pa; rho: kg/m^3): a quarter of the mass at each node.
ElementSetup tet4_setup(const Tet4Geometry& geo, double lambda, double mu, double rho);
/// Axisymmetric tri3 of nodes x (x, r): axi_tri3_lumped_mass.
ElementSetup axi_tri3_setup(const AxiTri3Geometry& geo, const std::array<Vec3, 3>& x, double lambda,
                            double mu, double rho);
/// bar2 of `length` (m, uniaxial strain: P-wave modulus lambda + 2 mu): half the mass at each node.
ElementSetup bar2_setup(double length, double lambda, double mu, double rho);

} // namespace shockfrac::solid
