// shadow_weighted_area: union of radial intervals (axisymmetric), raster of faces (3D).
#include "diagnostics/body_shadow.hpp"

#include "core/error.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/radial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace shockfrac::diagnostics {

namespace {

/// integral of g^2 dA over the annulus r0 <= r <= r1.
double annulus(double r0, double r1, waveform::RadialProfile profile) {
  const double outer = waveform::weighted_area(2.0 * r1, profile);
  return r0 > 0.0 ? outer - waveform::weighted_area(2.0 * r0, profile) : outer;
}

double axisymmetric_shadow(const solid::Mesh& m, waveform::RadialProfile profile) {
  std::vector<std::pair<double, double>> spans; // every element's radial extent
  for (std::size_t e = 0; e < m.elements(); ++e) {
    double lo = m.nodes[m.node(e, 0)][1], hi = lo;
    for (int a = 1; a < 3; ++a) {
      lo = std::min(lo, m.nodes[m.node(e, a)][1]);
      hi = std::max(hi, m.nodes[m.node(e, a)][1]);
    }
    spans.emplace_back(std::max(lo, 0.0), hi);
  }
  std::sort(spans.begin(), spans.end());
  double total = 0.0, lo = -1.0, hi = -1.0;
  for (const auto& [a, b] : spans) {
    if (a > hi) {
      if (hi > lo) total += annulus(lo, hi, profile);
      lo = a, hi = b;
    } else {
      hi = std::max(hi, b);
    }
  }
  if (hi > lo) total += annulus(lo, hi, profile);
  return total;
}

double cross2(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

double three_d_shadow(const solid::Mesh& m, waveform::RadialProfile profile, int cells) {
  double extent = 0.0;
  for (const auto& x : m.nodes) extent = std::max({extent, std::abs(x[1]), std::abs(x[2])});
  if (!(extent > 0.0)) return 0.0;
  // The raster: `cells` per extent, from 0 across a symmetry plane, else from -extent.
  const double d = extent / cells;
  const int ny = m.symmetry.y ? cells : 2 * cells, nz = m.symmetry.z ? cells : 2 * cells;
  const double y0 = m.symmetry.y ? 0.0 : -extent, z0 = m.symmetry.z ? 0.0 : -extent;
  std::vector<char> covered(static_cast<std::size_t>(ny) * nz, 0);
  for (const auto& f : m.faces) {
    const auto& p = m.nodes[f.nodes[0]];
    const auto& q = m.nodes[f.nodes[1]];
    const auto& s = m.nodes[f.nodes[2]];
    const double area = cross2(q[1] - p[1], q[2] - p[2], s[1] - p[1], s[2] - p[2]);
    if (std::abs(area) < 1e-30) continue; // edge-on: it shades nothing
    auto cell = [&](double v, double v0, int n) {
      return std::clamp(static_cast<int>(std::floor((v - v0) / d)), 0, n - 1);
    };
    const int i0 = cell(std::min({p[1], q[1], s[1]}), y0, ny);
    const int i1 = cell(std::max({p[1], q[1], s[1]}), y0, ny);
    const int j0 = cell(std::min({p[2], q[2], s[2]}), z0, nz);
    const int j1 = cell(std::max({p[2], q[2], s[2]}), z0, nz);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        const double y = y0 + (i + 0.5) * d, z = z0 + (j + 0.5) * d;
        const double w0 = cross2(q[1] - p[1], q[2] - p[2], y - p[1], z - p[2]);
        const double w1 = cross2(s[1] - q[1], s[2] - q[2], y - q[1], z - q[2]);
        const double w2 = cross2(p[1] - s[1], p[2] - s[2], y - s[1], z - s[2]);
        if ((w0 >= 0 && w1 >= 0 && w2 >= 0) || (w0 <= 0 && w1 <= 0 && w2 <= 0))
          covered[static_cast<std::size_t>(i) * nz + j] = 1;
      }
  }
  double total = 0.0;
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < nz; ++j)
      if (covered[static_cast<std::size_t>(i) * nz + j]) {
        const double r = std::hypot(y0 + (i + 0.5) * d, z0 + (j + 0.5) * d);
        const double g = waveform::radial_amplitude(profile, r);
        total += g * g * d * d;
      }
  return m.symmetry.factor() * total; // the mirror images across the symmetry planes
}

} // namespace

double shadow_weighted_area(const solid::Mesh& mesh, waveform::RadialProfile profile, int cells) {
  switch (mesh.type) {
  case solid::ElementType::tri3:
    return axisymmetric_shadow(mesh, profile);
  case solid::ElementType::tet4:
    return three_d_shadow(mesh, profile, cells);
  case solid::ElementType::bar2:
    break;
  }
  throw InputError("solid: the 1D bar has no cross-section to shade");
}

} // namespace shockfrac::diagnostics
