// SolidModel probes (interpolation at a point of the full body) and VTK-ready field views.
#include "core/error.hpp"
#include "solid/solid_model_impl.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::solid {

double SolidModel::sample(std::string_view field, Vec3 x) const {
  static constexpr std::string_view names[] = {
      "ux", "uy", "uz", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sigma_tt", "sigma1", "D"};
  int which = -1;
  for (int i = 0; i < 10; ++i)
    if (names[i] == field) which = i;
  if (which < 0)
    throw InputError(fmt::format("solid probe field '{}' is unknown; expected ux, uy, uz, "
                                 "sigma_xx, sigma_yy, sigma_zz, sigma_xy, sigma_tt, sigma1 or D",
                                 field));
  const auto& m = *impl_;
  // Map to the mesh frame: reflections across the symmetry planes (3d) or the rotation to
  // (x, r, 0) (axisymmetric).
  double sy = 1.0, sz = 1.0, cs = 1.0, sn = 0.0;
  Vec3 p = x;
  if (m.mesh.geometry == Geometry::three_d) {
    if (x[1] < 0 && m.mesh.symmetry.y) sy = -1.0, p[1] = -x[1];
    if (x[2] < 0 && m.mesh.symmetry.z) sz = -1.0, p[2] = -x[2];
  } else if (m.mesh.geometry == Geometry::axisymmetric) {
    const double r = std::hypot(x[1], x[2]);
    if (r > 0) cs = x[1] / r, sn = x[2] / r;
    p = {x[0], r, 0.0};
  } else {
    p = {x[0], 0.0, 0.0};
  }
  const auto hit = m.locator->locate(p);
  if (!hit) return std::numeric_limits<double>::quiet_NaN();
  const auto e = hit->element;
  const int npe = nodes_per_element(m.mesh.type);
  auto interp = [&](int c) {
    if (c >= m.nc) return 0.0;
    double s = 0.0;
    for (int a = 0; a < npe; ++a) s += hit->shape[a] * m.u[m.mesh.node(e, a) * m.nc + c];
    return s;
  };
  const bool axi = m.mesh.geometry == Geometry::axisymmetric;
  if (which <= 2) {
    if (which == 0) return interp(0);
    if (axi) return interp(1) * (which == 1 ? cs : sn);
    return interp(which) * (which == 1 ? sy : sz);
  }
  if (which == 8) return sigma1(e);
  if (which == 9) return m.states[e].D;
  const Sym6 s = m.element_stress(e);
  if (axi) { // (xx, rr, tt, xr) rotated by the angle of the point about x
    switch (which) {
    case 3:
      return s[0];
    case 4:
      return s[1] * cs * cs + s[2] * sn * sn;
    case 5:
      return s[1] * sn * sn + s[2] * cs * cs;
    case 6:
      return s[3] * cs;
    default:
      return s[2];
    }
  }
  switch (which) {
  case 3:
    return s[0];
  case 4:
    return s[1];
  case 5:
    return s[2];
  case 6:
    return sy * s[3];
  default: { // hoop direction (0, -z, y) / r in the mesh frame; sigma_zz on the axis
    const double r = std::hypot(p[1], p[2]);
    if (m.mesh.geometry != Geometry::three_d || r == 0.0) return s[2];
    const double ty = -p[2] / r, tz = p[1] / r;
    return ty * ty * s[1] + tz * tz * s[2] + 2.0 * ty * tz * s[4];
  }
  }
}

SolidFields SolidModel::fields() const {
  const auto& m = *impl_;
  SolidFields out;
  const std::size_t nn = nodes(), ne = elements();
  const int npe = nodes_per_element(m.mesh.type);
  out.points.resize(3 * nn);
  out.displacement.assign(3 * nn, 0.0);
  out.velocity.assign(3 * nn, 0.0);
  for (std::size_t i = 0; i < nn; ++i)
    for (int k = 0; k < 3; ++k) {
      out.points[3 * i + k] = m.mesh.nodes[i][k];
      if (k < m.nc) {
        out.displacement[3 * i + k] = m.u[i * m.nc + k];
        out.velocity[3 * i + k] = m.v[i * m.nc + k];
      }
    }
  const std::uint8_t type =
      m.mesh.type == ElementType::tet4 ? 10 : (m.mesh.type == ElementType::tri3 ? 5 : 3);
  out.connectivity.assign(m.mesh.connectivity.begin(), m.mesh.connectivity.end());
  out.offsets.resize(ne);
  out.types.assign(ne, type);
  out.stress.resize(6 * ne);
  out.sigma1.resize(ne);
  out.damage.resize(ne);
  out.eroded.resize(ne);
  out.strength = m.strength;
  for (std::size_t e = 0; e < ne; ++e) {
    out.offsets[e] = static_cast<std::int64_t>((e + 1) * npe);
    const Sym6 s = m.element_stress(e);
    std::copy(s.begin(), s.end(), out.stress.begin() + 6 * e);
    out.sigma1[e] = sigma1(e);
    out.damage[e] = m.states[e].D;
    out.eroded[e] = m.states[e].eroded ? 1.0 : 0.0;
  }
  return out;
}

SolidFields restrict_to_cells(const SolidFields& all, std::span<const std::uint8_t> keep) {
  const std::size_t nn = all.points.size() / 3, ne = all.types.size();
  if (keep.size() != ne)
    throw Error(fmt::format("solid fields: {} cell flags for {} cells", keep.size(), ne));
  std::vector<std::int64_t> index(nn, -1); // the new number of each node a kept cell uses
  std::vector<std::size_t> kept_nodes;     // and its old one
  SolidFields out;
  out.strength.reserve(all.strength.empty() ? 0 : ne);
  for (std::size_t e = 0; e < ne; ++e) {
    if (!keep[e]) continue;
    for (auto k = e ? all.offsets[e - 1] : 0; k < all.offsets[e]; ++k) {
      const auto old = std::size_t(all.connectivity[std::size_t(k)]);
      if (index[old] < 0) index[old] = std::int64_t(kept_nodes.size()), kept_nodes.push_back(old);
      out.connectivity.push_back(index[old]);
    }
    out.offsets.push_back(std::int64_t(out.connectivity.size()));
    out.types.push_back(all.types[e]);
    out.stress.insert(out.stress.end(), all.stress.begin() + 6 * e, all.stress.begin() + 6 * e + 6);
    out.sigma1.push_back(all.sigma1[e]);
    out.damage.push_back(all.damage[e]);
    out.eroded.push_back(all.eroded[e]);
    if (!all.strength.empty()) out.strength.push_back(all.strength[e]);
  }
  for (const auto n : kept_nodes)
    for (int k = 0; k < 3; ++k) {
      out.points.push_back(all.points[3 * n + k]);
      out.displacement.push_back(all.displacement[3 * n + k]);
      out.velocity.push_back(all.velocity[3 * n + k]);
    }
  return out;
}

} // namespace shockfrac::solid
