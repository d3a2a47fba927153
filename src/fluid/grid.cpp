// Grid construction (node placement per axis) and metrics for 1D/2D/axisymmetric/3D.
#include "fluid/grid.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace shockfrac::fluid {
namespace {

// Cells growing by `stretch` from h0 outward over `length`; common scale so the sum is exact.
std::vector<double> stretched_widths(double h0, double stretch, double length) {
  std::vector<double> w;
  if (length <= 0.0) return w;
  double sum = 0.0, cell = h0;
  while (sum < length * (1.0 - 1e-12)) {
    cell *= stretch;
    w.push_back(cell);
    sum += cell;
    if (w.size() > 10'000'000)
      throw InputError("fluid.grid.stretch: the stretched grid does not close");
  }
  const double scale = length / sum;
  for (double& x : w) x *= scale;
  return w;
}

void check(bool ok, const std::string& message) {
  if (!ok) throw InputError(message);
}

} // namespace

std::vector<double> axis_nodes(double min, double max, double h, bool refine, double refine_lo,
                               double refine_hi, double stretch, int axis) {
  // Bounds that passed fluid::validate_grid (fluid_options.hpp), the one check of them.
  assert(std::isfinite(h) && h > 0.0 && max > min && stretch >= 1.0 && stretch <= 2.0);
  (void)axis;
  double a = min, b = max;
  if (refine) {
    a = std::max(min, refine_lo);
    b = std::min(max, refine_hi);
    assert(b > a);
  }
  const double uniform_length = b - a;
  const long n_uniform = std::max(1L, long(std::ceil(uniform_length / h * (1.0 - 1e-12))));
  check(n_uniform < 100'000'000, fmt::format("fluid.grid.h: {} m gives too many cells", h));
  const double hu = uniform_length / double(n_uniform);
  const std::vector<double> lower = stretched_widths(hu, stretch, a - min);
  const std::vector<double> upper = stretched_widths(hu, stretch, max - b);
  std::vector<double> nodes;
  nodes.reserve(lower.size() + std::size_t(n_uniform) + upper.size() + 1);
  nodes.push_back(min);
  double x = min;
  for (auto it = lower.rbegin(); it != lower.rend(); ++it) nodes.push_back(x += *it);
  if (!lower.empty()) nodes.back() = a;
  for (long i = 1; i <= n_uniform; ++i)
    nodes.push_back(a + uniform_length * double(i) / double(n_uniform));
  x = b;
  for (double w : upper) nodes.push_back(x += w);
  nodes.back() = max;
  return nodes;
}

Grid::Grid(Geometry geometry, const GridOptions& o, const GridBox& box)
    : geometry_(geometry), symmetry_(o.symmetry), dims_(shockfrac::dimensions(geometry)) {
  validate_grid(o, geometry); // the one check of the bounds, also for grids built without io
  for (int a = 0; a < 3; ++a) {
    if (a < dims_) {
      nodes_[a] = axis_nodes(o.min[a], o.max[a], o.h, o.refine, o.refine ? o.refine_min[a] : 0.0,
                             o.refine ? o.refine_max[a] : 0.0, o.stretch, a);
      n_[a] = int(nodes_[a].size()) - 1;
      g_[a] = ghost_layers;
    } else {
      nodes_[a] = {0.0};
      n_[a] = 1;
      g_[a] = 0;
    }
  }
  const auto ext = storage_extent();
  stride_ = {1, ext[0], std::ptrdiff_t(ext[0]) * ext[1]};
  storage_ = std::size_t(ext[0]) * ext[1] * ext[2];
  for (int a = 0; a < 3; ++a) {
    const int m = ext[a], g = g_[a];
    centre_[a].assign(m, 0.0);
    width_[a].assign(m, 1.0);
    if (a < dims_) {
      // Ghost widths mirror the interior cells next to the boundary.
      for (int s = 0; s < m; ++s) {
        const int i = s - g;
        int mirror = i;
        if (i < 0) mirror = -1 - i;
        if (i >= n_[a]) mirror = 2 * n_[a] - 1 - i;
        width_[a][s] = nodes_[a][mirror + 1] - nodes_[a][mirror];
      }
      for (int s = g; s < g + n_[a]; ++s)
        centre_[a][s] = 0.5 * (nodes_[a][s - g] + nodes_[a][s - g + 1]);
      for (int s = g - 1; s >= 0; --s)
        centre_[a][s] = centre_[a][s + 1] - 0.5 * (width_[a][s] + width_[a][s + 1]);
      for (int s = g + n_[a]; s < m; ++s)
        centre_[a][s] = centre_[a][s - 1] + 0.5 * (width_[a][s] + width_[a][s - 1]);
    }
    // Volume factor per axis and face weights A/V; only the radial axis differs.
    volume_[a] = width_[a];
    lo_weight_[a].assign(m, 0.0);
    hi_weight_[a].assign(m, 0.0);
    const bool radial = geometry == Geometry::axisymmetric && a == 1;
    for (int s = 0; s < m; ++s) {
      if (radial) {
        const double r = centre_[a][s], dr = width_[a][s];
        volume_[a][s] = std::abs(r) * dr;
        const double r_lo = r - 0.5 * dr, r_hi = r + 0.5 * dr;
        lo_weight_[a][s] = std::abs(r_lo) / volume_[a][s];
        hi_weight_[a][s] = std::abs(r_hi) / volume_[a][s];
      } else {
        lo_weight_[a][s] = hi_weight_[a][s] = a < dims_ ? 1.0 / width_[a][s] : 0.0;
      }
    }
  }
  source_.assign(storage_extent()[1], 0.0);
  if (geometry == Geometry::axisymmetric)
    for (int s = 0; s < storage_extent()[1]; ++s) source_[s] = 1.0 / std::abs(centre_[1][s]);
  global_n_ = n_;
  for (int a = 0; a < 3; ++a)
    global_centre_[a].assign(centre_[a].begin() + g_[a], centre_[a].begin() + g_[a] + n_[a]);
  keep_box(box);
}

void Grid::keep_box(const GridBox& box) {
  // The metrics were computed on the whole grid: the box's, ghosts included, are a slice of them.
  for (int a = 0; a < dims_; ++a) {
    const int lo = box.lo[a], hi = box.hi[a] > 0 ? box.hi[a] : n_[a];
    const bool cut = lo > 0 || hi < n_[a]; // a neighbour fills ghost_layers cells from its box
    if (lo < 0 || hi > n_[a] || hi - lo < (cut ? ghost_layers : 1))
      throw InputError(fmt::format("fluid grid box: cells [{}, {}) along axis {} of a grid of {} "
                                   "(expected a range of at least {} cells inside it)",
                                   lo, hi, a, n_[a], cut ? ghost_layers : 1));
    const auto slice = [&](std::vector<double>& v, int first, int count) {
      v = std::vector<double>(v.begin() + first, v.begin() + first + count);
    };
    const int extent = hi - lo + 2 * g_[a];
    for (auto* v : {&centre_[a], &width_[a], &lo_weight_[a], &hi_weight_[a], &volume_[a]})
      slice(*v, lo, extent);
    if (a == 1) slice(source_, lo, extent);
    slice(nodes_[a], lo, hi - lo + 1);
    offset_[a] = lo;
    n_[a] = hi - lo;
  }
  const auto ext = storage_extent();
  stride_ = {1, ext[0], std::ptrdiff_t(ext[0]) * ext[1]};
  storage_ = std::size_t(ext[0]) * ext[1] * ext[2];
}

IndexBox Grid::interior() const {
  return {{g_[0], g_[1], g_[2]}, {g_[0] + n_[0], g_[1] + n_[1], g_[2] + n_[2]}};
}

std::array<int, 3> Grid::coordinates(std::size_t cell) const {
  const auto c = std::ptrdiff_t(cell);
  return {int(c % stride_[1]), int((c / stride_[1]) % (stride_[2] / stride_[1])),
          int(c / stride_[2])};
}

bool Grid::is_interior(std::size_t cell) const {
  const auto ijk = coordinates(cell);
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < g_[a] || ijk[a] >= g_[a] + n_[a]) return false;
  return true;
}

IndexBox Grid::held() const {
  IndexBox b = interior();
  for (int a = 0; a < dims_; ++a) {
    if (offset_[a] > 0) b.lo[a] -= g_[a];
    if (offset_[a] + n_[a] < global_n_[a]) b.hi[a] += g_[a];
  }
  return b;
}

bool Grid::is_global_interior(std::size_t cell) const {
  const auto ijk = coordinates(cell);
  const IndexBox b = held();
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < b.lo[a] || ijk[a] >= b.hi[a]) return false;
  return true;
}

std::array<double, 3> Grid::centre(std::size_t cell) const {
  const auto ijk = coordinates(cell);
  return {centre_[0][ijk[0]], centre_[1][ijk[1]], centre_[2][ijk[2]]};
}

double Grid::volume(std::size_t cell) const {
  const auto ijk = coordinates(cell);
  return volume_[0][ijk[0]] * volume_[1][ijk[1]] * volume_[2][ijk[2]];
}

double Grid::face_area(std::size_t cell, int axis, int side) const {
  const auto ijk = coordinates(cell);
  return face_weight(axis, ijk[axis], side) * volume(cell);
}

double Grid::full_domain_factor() const {
  switch (geometry_) {
  case Geometry::axisymmetric:
    return 2.0 * std::numbers::pi;
  case Geometry::three_d:
    return symmetry_.factor();
  default:
    return 1.0;
  }
}

double Grid::min_width() const {
  double m = std::numeric_limits<double>::max();
  for (int a = 0; a < dims_; ++a)
    for (int s = g_[a]; s < g_[a] + n_[a]; ++s) m = std::min(m, width_[a][s]);
  return m;
}

} // namespace shockfrac::fluid
