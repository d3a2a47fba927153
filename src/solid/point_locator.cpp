// Uniform-bin point location with barycentric inside tests.
#include "solid/point_locator.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::solid {

PointLocator::PointLocator(const Mesh& mesh) : mesh_(&mesh) {
  dim_ = dimensions(mesh.geometry);
  const int npe = nodes_per_element(mesh.type);
  std::array<double, 3> hi{};
  lo_ = {1e300, 1e300, 1e300};
  hi = {-1e300, -1e300, -1e300};
  for (const auto& x : mesh.nodes)
    for (int k = 0; k < dim_; ++k) lo_[k] = std::min(lo_[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  double measure = 1.0;
  for (int k = 0; k < dim_; ++k) measure *= std::max(hi[k] - lo_[k], 1e-300);
  const double ne = static_cast<double>(std::max<std::size_t>(mesh.elements(), 1));
  const double cell = 2.0 * std::pow(measure / ne, 1.0 / dim_);
  for (int k = 0; k < dim_; ++k) {
    n_[k] = std::clamp(static_cast<int>(std::ceil((hi[k] - lo_[k]) / cell)), 1, 4096);
    cell_[k] = std::max(hi[k] - lo_[k], 1e-300) / n_[k];
  }
  const std::size_t nbins = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  auto range = [&](std::size_t e, auto&& visit) {
    std::array<int, 3> a{0, 0, 0}, b{0, 0, 0};
    for (int k = 0; k < dim_; ++k) {
      double mn = 1e300, mx = -1e300;
      for (int v = 0; v < npe; ++v) {
        const double c = mesh.nodes[mesh.node(e, v)][k];
        mn = std::min(mn, c), mx = std::max(mx, c);
      }
      a[k] = std::clamp(static_cast<int>(std::floor((mn - lo_[k]) / cell_[k])), 0, n_[k] - 1);
      b[k] = std::clamp(static_cast<int>(std::floor((mx - lo_[k]) / cell_[k])), 0, n_[k] - 1);
    }
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i)
          visit((static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i);
  };
  start_.assign(nbins + 1, 0);
  for (std::size_t e = 0; e < mesh.elements(); ++e)
    range(e, [&](std::size_t bin) { ++start_[bin + 1]; });
  for (std::size_t b = 0; b < nbins; ++b) start_[b + 1] += start_[b];
  items_.resize(start_[nbins]);
  auto fill = start_;
  for (std::size_t e = 0; e < mesh.elements(); ++e)
    range(e, [&](std::size_t bin) { items_[fill[bin]++] = static_cast<std::uint32_t>(e); });
}

std::optional<std::array<double, 4>> PointLocator::shape(std::uint32_t e,
                                                         const std::array<double, 3>& p) const {
  const auto& m = *mesh_;
  const double tol = 1e-9;
  std::array<double, 4> N{};
  if (m.type == ElementType::bar2) {
    const double a = m.nodes[m.node(e, 0)][0], b = m.nodes[m.node(e, 1)][0];
    N[1] = (p[0] - a) / (b - a);
    N[0] = 1.0 - N[1];
  } else if (m.type == ElementType::tri3) {
    const auto& a = m.nodes[m.node(e, 0)];
    const auto& b = m.nodes[m.node(e, 1)];
    const auto& c = m.nodes[m.node(e, 2)];
    const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    N[1] = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / det;
    N[2] = ((b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1])) / det;
    N[0] = 1.0 - N[1] - N[2];
  } else {
    std::array<std::array<double, 3>, 3> J{};
    const auto& a = m.nodes[m.node(e, 0)];
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) J[k][v] = m.nodes[m.node(e, v + 1)][k] - a[k];
    const std::array<double, 3> r{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    auto det3 = [](const std::array<std::array<double, 3>, 3>& M) {
      return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
             M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
             M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    };
    const double det = det3(J);
    for (int v = 0; v < 3; ++v) {
      auto Jv = J;
      for (int k = 0; k < 3; ++k) Jv[k][v] = r[k];
      N[v + 1] = det3(Jv) / det;
    }
    N[0] = 1.0 - N[1] - N[2] - N[3];
  }
  const int npe = nodes_per_element(m.type);
  for (int v = 0; v < npe; ++v)
    if (N[v] < -tol) return std::nullopt;
  return N;
}

std::optional<PointLocator::Hit> PointLocator::locate(const std::array<double, 3>& x) const {
  std::array<int, 3> b{0, 0, 0};
  for (int k = 0; k < dim_; ++k) {
    const double t = (x[k] - lo_[k]) / cell_[k];
    if (t < -1e-9 * n_[k] || t > n_[k] * (1.0 + 1e-9)) return std::nullopt;
    b[k] = std::clamp(static_cast<int>(std::floor(t)), 0, n_[k] - 1);
  }
  const std::size_t bin = (static_cast<std::size_t>(b[2]) * n_[1] + b[1]) * n_[0] + b[0];
  for (auto i = start_[bin]; i < start_[bin + 1]; ++i)
    if (auto N = shape(items_[i], x)) return Hit{items_[i], *N};
  return std::nullopt;
}

} // namespace shockfrac::solid
