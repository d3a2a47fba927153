// Pointwise element kernels (physics.md 3.4): geometry, strain, stress, nodal internal force and
// the maximum principal stress of the constant-strain tet4, the axisymmetric tri3 (hoop strain
// u_r / r, B at the centroid) and the uniaxial-strain bar2. No mesh, no loops.
#pragma once

#include "core/vec3.hpp"
#include "solid/principal_stress.hpp"

#include <array>
#include <cmath>

namespace shockfrac::solid {

/// tet4: shape-function gradients (node a: g[3a..3a+2], 1/m) and volume (m^3).
struct Tet4Geometry {
  std::array<double, 12> g{};
  double volume = 0.0;
};
Tet4Geometry tet4_geometry(const std::array<Vec3, 4>& x);

/// Axisymmetric tri3 in (x, r): gradients b = dN/dx, c = dN/dr, centroid radius, planar area and
/// the weight 2 pi r_bar A (full revolution, m^3).
struct AxiTri3Geometry {
  std::array<double, 3> b{}, c{};
  double r_bar = 0.0, area = 0.0, weight = 0.0;
};
AxiTri3Geometry axi_tri3_geometry(const std::array<Vec3, 3>& x);

/// Lumped nodal masses of an axisymmetric triangle, m_i = (pi rho A / 6)(2 r_i + r_j + r_k), kg.
std::array<double, 3> axi_tri3_lumped_mass(const AxiTri3Geometry& geo, const std::array<Vec3, 3>& x,
                                           double rho);

/// Isotropic Hooke's law with Lame constants (Pa) on a tensor-shear strain.
inline Sym6 hooke(const Sym6& e, double lambda, double mu) {
  const double p = lambda * (e[0] + e[1] + e[2]);
  return {p + 2 * mu * e[0], p + 2 * mu * e[1], p + 2 * mu * e[2],
          2 * mu * e[3],     2 * mu * e[4],     2 * mu * e[5]};
}

/// tet4 strain from nodal displacements u (node a: u[3a..3a+2]).
inline Sym6 tet4_strain(const std::array<double, 12>& g, const std::array<double, 12>& u) {
  Sym6 e{};
  for (int a = 0; a < 4; ++a) {
    const double gx = g[3 * a], gy = g[3 * a + 1], gz = g[3 * a + 2];
    const double ux = u[3 * a], uy = u[3 * a + 1], uz = u[3 * a + 2];
    e[0] += gx * ux;
    e[1] += gy * uy;
    e[2] += gz * uz;
    e[3] += 0.5 * (gy * ux + gx * uy);
    e[4] += 0.5 * (gz * uy + gy * uz);
    e[5] += 0.5 * (gz * ux + gx * uz);
  }
  return e;
}

/// tet4 internal nodal forces f_a = V sigma grad N_a (N).
inline std::array<double, 12> tet4_force(const std::array<double, 12>& g, double volume,
                                         const Sym6& s) {
  std::array<double, 12> f{};
  for (int a = 0; a < 4; ++a) {
    const double gx = g[3 * a] * volume, gy = g[3 * a + 1] * volume, gz = g[3 * a + 2] * volume;
    f[3 * a] = s[0] * gx + s[3] * gy + s[5] * gz;
    f[3 * a + 1] = s[3] * gx + s[1] * gy + s[4] * gz;
    f[3 * a + 2] = s[5] * gx + s[4] * gy + s[2] * gz;
  }
  return f;
}

/// Axisymmetric tri3 strain (xx, rr, tt, xr) from u = (u_x, u_r) per node; hoop
/// u_r(centroid)/r_bar.
inline Sym6 axi_tri3_strain(const AxiTri3Geometry& g, const std::array<double, 6>& u) {
  Sym6 e{};
  for (int a = 0; a < 3; ++a) {
    e[0] += g.b[a] * u[2 * a];
    e[1] += g.c[a] * u[2 * a + 1];
    e[2] += u[2 * a + 1];
    e[3] += 0.5 * (g.c[a] * u[2 * a] + g.b[a] * u[2 * a + 1]);
  }
  e[2] /= 3.0 * g.r_bar;
  return e;
}

/// Axisymmetric tri3 nodal forces (x, r per node) 2 pi r_bar A B^T sigma (N, full revolution).
inline std::array<double, 6> axi_tri3_force(const AxiTri3Geometry& g, const Sym6& s) {
  std::array<double, 6> f{};
  const double hoop = s[2] / (3.0 * g.r_bar);
  for (int a = 0; a < 3; ++a) {
    f[2 * a] = g.weight * (g.b[a] * s[0] + g.c[a] * s[3]);
    f[2 * a + 1] = g.weight * (g.c[a] * s[1] + hoop + g.b[a] * s[3]);
  }
  return f;
}

/// Largest squared angular frequency (1/s^2) of one element with its lumped mass: element-wise
/// bound of the global one; the explicit step is stable for dt <= 2 / omega.
double tet4_max_omega2(const Tet4Geometry& g, double lambda, double mu, double rho);
double axi_tri3_max_omega2(const AxiTri3Geometry& g, const std::array<double, 3>& mass,
                           double lambda, double mu);

} // namespace shockfrac::solid
