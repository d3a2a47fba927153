// Element geometry and the element-wise stability bound (largest eigenvalue of M^-1 K).
#include "solid/elements.hpp"

#include <Eigen/Dense>
#include <numbers>

namespace shockfrac::solid {

Tet4Geometry tet4_geometry(const std::array<Vec3, 4>& x) {
  Eigen::Matrix3d J;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 3; ++k) J(k, a) = x[a + 1][k] - x[0][k];
  const double det = J.determinant();
  const Eigen::Matrix3d inv = J.inverse(); // row a: grad of N_{a+1}
  Tet4Geometry g;
  g.volume = det / 6.0;
  for (int k = 0; k < 3; ++k) {
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      g.g[3 * (a + 1) + k] = inv(a, k);
      sum += inv(a, k);
    }
    g.g[k] = -sum;
  }
  return g;
}

AxiTri3Geometry axi_tri3_geometry(const std::array<Vec3, 3>& x) {
  AxiTri3Geometry g;
  const double twice_area =
      (x[1][0] - x[0][0]) * (x[2][1] - x[0][1]) - (x[2][0] - x[0][0]) * (x[1][1] - x[0][1]);
  for (int a = 0; a < 3; ++a) {
    const auto& p = x[(a + 1) % 3];
    const auto& q = x[(a + 2) % 3];
    g.b[a] = (p[1] - q[1]) / twice_area;
    g.c[a] = (q[0] - p[0]) / twice_area;
  }
  g.area = 0.5 * twice_area;
  g.r_bar = (x[0][1] + x[1][1] + x[2][1]) / 3.0;
  g.weight = 2.0 * std::numbers::pi * g.r_bar * g.area;
  return g;
}

std::array<double, 3> axi_tri3_lumped_mass(const AxiTri3Geometry& geo, const std::array<Vec3, 3>& x,
                                           double rho) {
  const double k = std::numbers::pi * rho * geo.area / 6.0;
  const double sum = x[0][1] + x[1][1] + x[2][1];
  return {k * (sum + x[0][1]), k * (sum + x[1][1]), k * (sum + x[2][1])};
}

namespace {

Eigen::Matrix<double, 6, 6> voigt_elasticity(double lambda, double mu) {
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) D(i, j) = lambda;
    D(i, i) += 2 * mu;
    D(i + 3, i + 3) = mu; // engineering shear
  }
  return D;
}

} // namespace

double tet4_max_omega2(const Tet4Geometry& g, double lambda, double mu, double rho) {
  // Nonzero spectrum of M^-1 K with M = rho V / 4 per dof and K = V B^T D B: that of
  // (4 / rho) L^T (B B^T) L with D = L L^T (6x6).
  Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
  for (int a = 0; a < 4; ++a) {
    const double gx = g.g[3 * a], gy = g.g[3 * a + 1], gz = g.g[3 * a + 2];
    B(0, 3 * a) = gx;
    B(1, 3 * a + 1) = gy;
    B(2, 3 * a + 2) = gz;
    B(3, 3 * a) = gy, B(3, 3 * a + 1) = gx;
    B(4, 3 * a + 1) = gz, B(4, 3 * a + 2) = gy;
    B(5, 3 * a) = gz, B(5, 3 * a + 2) = gx;
  }
  const Eigen::Matrix<double, 6, 6> L = voigt_elasticity(lambda, mu).llt().matrixL();
  const Eigen::Matrix<double, 6, 6> A = L.transpose() * (B * B.transpose()) * L;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(A, Eigen::EigenvaluesOnly);
  return 4.0 / rho * es.eigenvalues().maxCoeff();
}

double axi_tri3_max_omega2(const AxiTri3Geometry& g, const std::array<double, 3>& mass,
                           double lambda, double mu) {
  Eigen::Matrix<double, 4, 6> B = Eigen::Matrix<double, 4, 6>::Zero();
  for (int a = 0; a < 3; ++a) {
    B(0, 2 * a) = g.b[a];
    B(1, 2 * a + 1) = g.c[a];
    B(2, 2 * a + 1) = 1.0 / (3.0 * g.r_bar);
    B(3, 2 * a) = g.c[a], B(3, 2 * a + 1) = g.b[a];
  }
  Eigen::Matrix4d D = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) D(i, j) = lambda;
    D(i, i) += 2 * mu;
  }
  D(3, 3) = mu;
  Eigen::Matrix<double, 6, 6> K = g.weight * B.transpose() * D * B;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) K(i, j) /= std::sqrt(mass[i / 2] * mass[j / 2]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(K, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

} // namespace shockfrac::solid
