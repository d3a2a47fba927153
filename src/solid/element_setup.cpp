// The setup of tet4, axisymmetric tri3 and bar2 elements from their geometry.
#include "solid/element_setup.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::solid {

ElementSetup tet4_setup(const Tet4Geometry& geo, double lambda, double mu, double rho) {
  ElementSetup s;
  s.volume = geo.volume;
  for (int a = 0; a < 4; ++a) s.nodal_mass[a] = rho * geo.volume / 4.0;
  s.omega2 = tet4_max_omega2(geo, lambda, mu, rho);
  double gmax = 0.0; // |grad N_a| = area_a / (3 V): smallest altitude = 1 / max |grad N|
  for (int a = 0; a < 4; ++a)
    gmax = std::max(gmax, std::hypot(geo.g[3 * a], geo.g[3 * a + 1], geo.g[3 * a + 2]));
  s.size = 1.0 / gmax;
  return s;
}

ElementSetup axi_tri3_setup(const AxiTri3Geometry& geo, const std::array<Vec3, 3>& x, double lambda,
                            double mu, double rho) {
  ElementSetup s;
  s.volume = geo.weight;
  const auto mass = axi_tri3_lumped_mass(geo, x, rho);
  for (int a = 0; a < 3; ++a) s.nodal_mass[a] = mass[a];
  s.omega2 = axi_tri3_max_omega2(geo, mass, lambda, mu);
  double gmax = 0.0;
  for (int a = 0; a < 3; ++a) gmax = std::max(gmax, std::hypot(geo.b[a], geo.c[a]));
  s.size = 1.0 / gmax;
  return s;
}

ElementSetup bar2_setup(double length, double lambda, double mu, double rho) {
  ElementSetup s;
  s.volume = length;
  s.nodal_mass[0] = s.nodal_mass[1] = 0.5 * rho * length;
  s.omega2 = 4.0 * (lambda + 2.0 * mu) / (rho * length * length);
  s.size = length;
  return s;
}

} // namespace shockfrac::solid
