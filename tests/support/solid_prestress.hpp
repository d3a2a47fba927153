// A solid test's starting state: a displacement giving sigma_xx from 0 at x = 0 to about 80 MPa
// at x = length (u_x = eps x^2 / length with eps = 40 MPa / (lambda0 + 2 mu0)).
#pragma once

#include "solid/solid_model.hpp"

#include <vector>

namespace shockfrac::test {

inline void prestress_along_x(solid::SolidModel& m, double length) {
  const int nc = m.components();
  const double eps = 40e6 / (m.material().lambda0() + 2 * m.material().mu0());
  std::vector<double> u(nc * m.nodes(), 0.0);
  for (std::size_t i = 0; i < m.nodes(); ++i) {
    const double x = m.mesh().nodes[i][0];
    u[nc * i] = eps * x * x / length;
  }
  m.set_displacement(u);
}

} // namespace shockfrac::test
