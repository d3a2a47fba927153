// The tet4 element kernel (physics.md 3.4) on a block of consecutive elements at once, structure
// of arrays out, one vector lane per element: strain, Hooke stress at a stiffness factor k,
// strain energy and nodal internal forces. The operations are those of elements.hpp's tet4_strain,
// hooke and tet4_force in the same order, so each element gets the bits of the scalar kernel
// (tested in test_thread_count.cpp).
#pragma once

#include "solid/principal_stress.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace shockfrac::solid {

inline constexpr int tet4_lanes = 32;

struct Tet4Block {
  alignas(64) std::array<std::array<double, tet4_lanes>, 6> s;  // Pa
  alignas(64) std::array<double, tet4_lanes> energy;            // J
  alignas(64) std::array<std::array<double, tet4_lanes>, 12> f; // N, node a: f[3a..3a+2]
  alignas(64) std::array<double, tet4_lanes> k;                 // in: stiffness factors
};

/// Elements first .. first + count - 1 (count <= tet4_lanes): packed operators (grad N_1..N_3,
/// volume), connectivity (4 per element), nodal displacements u (3 per node), Lame constants of
/// the undamaged material; out.k holds each element's stiffness factor.
inline void tet4_block(const std::array<double, 10>* packed, const std::uint32_t* conn,
                       const double* u, double lam0, double mu0, int count, Tet4Block& out) {
  // Transposed in: the operators and the nodal displacements, lane by lane.
  alignas(64) double c[10][tet4_lanes], ue[12][tet4_lanes];
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < 10; ++j) c[j][i] = packed[i][j];
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) ue[3 * a + k][i] = u[3 * std::size_t(conn[4 * i + a]) + k];
  }
#pragma omp simd
  for (int i = 0; i < count; ++i) {
    double g[12];
    for (int k = 0; k < 3; ++k) {
      g[3 + k] = c[k][i], g[6 + k] = c[3 + k][i], g[9 + k] = c[6 + k][i];
      g[k] = -(c[k][i] + c[3 + k][i] + c[6 + k][i]);
    }
    const double volume = c[9][i], factor = out.k[i];
    // tet4_strain
    double e0 = 0.0, e1 = 0.0, e2 = 0.0, e3 = 0.0, e4 = 0.0, e5 = 0.0;
    for (int a = 0; a < 4; ++a) {
      const double gx = g[3 * a], gy = g[3 * a + 1], gz = g[3 * a + 2];
      const double ux = ue[3 * a][i], uy = ue[3 * a + 1][i], uz = ue[3 * a + 2][i];
      e0 += gx * ux;
      e1 += gy * uy;
      e2 += gz * uz;
      e3 += 0.5 * (gy * ux + gx * uy);
      e4 += 0.5 * (gz * uy + gy * uz);
      e5 += 0.5 * (gz * ux + gx * uz);
    }
    // hooke
    const double lambda = factor * lam0, mu = factor * mu0;
    const double p = lambda * (e0 + e1 + e2);
    const double s0 = p + 2 * mu * e0, s1 = p + 2 * mu * e1, s2 = p + 2 * mu * e2;
    const double s3 = 2 * mu * e3, s4 = 2 * mu * e4, s5 = 2 * mu * e5;
    double energy = 0.0;
    energy += 0.5 * volume * (s0 * e0 + s1 * e1 + s2 * e2 + 2.0 * (s3 * e3 + s4 * e4 + s5 * e5));
    // tet4_force
    for (int a = 0; a < 4; ++a) {
      const double gx = g[3 * a] * volume, gy = g[3 * a + 1] * volume, gz = g[3 * a + 2] * volume;
      out.f[3 * a][i] = s0 * gx + s3 * gy + s5 * gz;
      out.f[3 * a + 1][i] = s3 * gx + s1 * gy + s4 * gz;
      out.f[3 * a + 2][i] = s5 * gx + s4 * gy + s2 * gz;
    }
    out.s[0][i] = s0, out.s[1][i] = s1, out.s[2][i] = s2;
    out.s[3][i] = s3, out.s[4][i] = s4, out.s[5][i] = s5;
    out.energy[i] = energy;
  }
}

} // namespace shockfrac::solid
