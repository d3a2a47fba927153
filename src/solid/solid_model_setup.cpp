// The steps of SolidModel's construction after the mesh and the material: per-element operators
// (element_setup.hpp), bulk viscosity, lumped nodal masses with the symmetry constraints, and the
// nonlocal average.
#include "solid/element_setup.hpp"
#include "solid/solid_model_impl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shockfrac::solid {

ElementBounds SolidModel::Impl::set_up_elements() {
  const std::size_t ne = mesh.elements();
  const int npe = nodes_per_element(mesh.type);
  const double rho = material.rho, lam = material.lambda0(), mu = material.mu0();
  element_mass.assign(ne * npe, 0.0);
  element_volume.assign(ne, 0.0);
  states.assign(ne, {});
  ElementBounds bounds{std::vector<double>(ne), std::vector<double>(ne)};
  auto xs = [&](std::size_t e, int a) { return mesh.nodes[mesh.node(e, a)]; };
  switch (mesh.type) {
  case ElementType::tet4:
    tet_packed.resize(ne);
    break;
  case ElementType::tri3:
    tri.resize(ne);
    break;
  case ElementType::bar2:
    bar_inv_length.resize(ne);
    break;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t ei = 0; ei < static_cast<std::ptrdiff_t>(ne); ++ei) {
    const auto e = static_cast<std::size_t>(ei);
    ElementSetup setup;
    switch (mesh.type) {
    case ElementType::tet4: {
      const auto geo = tet4_geometry({xs(e, 0), xs(e, 1), xs(e, 2), xs(e, 3)});
      for (int k = 0; k < 9; ++k) tet_packed[e][k] = geo.g[3 + k];
      tet_packed[e][9] = geo.volume;
      setup = tet4_setup(geo, lam, mu, rho);
      break;
    }
    case ElementType::tri3: {
      const std::array<Vec3, 3> x{xs(e, 0), xs(e, 1), xs(e, 2)};
      tri[e] = axi_tri3_geometry(x);
      setup = axi_tri3_setup(tri[e], x, lam, mu, rho);
      break;
    }
    case ElementType::bar2: {
      const double h = xs(e, 1)[0] - xs(e, 0)[0];
      bar_inv_length[e] = 1.0 / h;
      setup = bar2_setup(h, lam, mu, rho);
      break;
    }
    }
    element_volume[e] = setup.volume;
    for (int a = 0; a < npe; ++a) element_mass[npe * e + a] = setup.nodal_mass[a];
    bounds.omega2[e] = setup.omega2;
    bounds.size[e] = setup.size;
  }
  return bounds;
}

void SolidModel::Impl::set_up_bulk_viscosity(ElementBounds bounds) {
  const std::size_t ne = mesh.elements();
  const double rho = material.rho, lam = material.lambda0(), mu = material.mu0();
  const double K = lam + 2.0 * mu / 3.0;
  viscous_xi_per_speed.resize(ne);
  for (std::size_t e = 0; e < ne; ++e)
    viscous_xi_per_speed[e] = rho * bounds.size[e] * std::sqrt(bounds.omega2[e]) / (2.0 * K);
  // A constant stable step (steps that vary pump the highest mode): the quadratic term is
  // allowed up to h |d| / C_L = viscous_rate_allowance; element_pass refuses a faster rate.
  const auto& bv = options.bulk_viscosity;
  viscous_xi = (bv.linear + bv.quadratic * viscous_rate_allowance) * material.C_L() *
               *std::max_element(viscous_xi_per_speed.begin(), viscous_xi_per_speed.end());
  element_size = std::move(bounds.size);
  viscous_q.assign(ne, 0.0); // physics.md 6.2: E_q
}

void SolidModel::Impl::set_up_nodal_masses() {
  const std::size_t ne = mesh.elements(), nn = mesh.nodes.size();
  const int npe = nodes_per_element(mesh.type);
  mass.assign(nn, 0.0);
  intact.assign(nn, 0);
  for (std::size_t e = 0; e < ne; ++e)
    for (int a = 0; a < npe; ++a) {
      mass[mesh.node(e, a)] += element_mass[e * npe + a];
      ++intact[mesh.node(e, a)];
    }
  inv_mass.assign(nn * nc, 0.0);
  for (std::size_t i = 0; i < nn; ++i)
    for (int c = 0; c < nc; ++c) inv_mass[i * nc + c] = mass[i] > 0 ? 1.0 / mass[i] : 0.0;
  // Symmetry: u_y = 0 on y = 0, u_z = 0 on z = 0, u_r = 0 on the axis.
  for (const auto& f : mesh.faces) {
    const int c = f.tag == FaceTag::symmetry_z ? 2 : 1;
    if (f.tag == FaceTag::symmetry_y || f.tag == FaceTag::symmetry_z || f.tag == FaceTag::axis)
      for (int a = 0; a < nodes_per_face(mesh.type); ++a) inv_mass[f.nodes[a] * nc + c] = 0.0;
  }
  if (mesh.type == ElementType::tri3) {
    double rmax = 0.0;
    for (const auto& x : mesh.nodes) rmax = std::max(rmax, x[1]);
    for (std::size_t i = 0; i < nn; ++i)
      if (mesh.nodes[i][1] <= 1e-9 * rmax) inv_mass[2 * i + 1] = 0.0;
  }
}

void SolidModel::Impl::set_up_nonlocal() {
  const std::size_t ne = mesh.elements();
  const auto& reg = options.damage.regularization;
  std::vector<Vec3> centroids(ne);
  for (std::size_t e = 0; e < ne; ++e) centroids[e] = centroid(e);
  nonlocal = std::make_unique<NonlocalAverage>(mesh, centroids, element_volume, reg.length);
  sigma1_sum.assign(ne, 0.0);
  sigma_bar.assign(ne, -std::numeric_limits<double>::infinity());
  const double interval =
      reg.update_interval > 0.0 ? reg.update_interval : reg.length / material.C_L();
  window_length = std::max(1, static_cast<int>(interval / (options.dt_safety * critical_dt)));
}

} // namespace shockfrac::solid
