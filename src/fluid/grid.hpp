// Cell-centred Cartesian grid (physics.md 3.1): per axis uniform inside the refine box and
// geometrically stretched outside it, three ghost layers per active axis (the MP5 stencil),
// x-fastest SoA indexing. The metrics (volumes, face areas, the axisymmetric source weight) are the
// only place that knows the geometry.
#pragma once

#include "core/geometry.hpp"
#include "fluid/fluid_options.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace shockfrac::fluid {

/// A half-open box of storage indices [lo, hi) per axis; every loop runs over one.
struct IndexBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{1, 1, 1};
};

/// The part of the global grid a rank owns (design.md 6): global interior cells [lo, hi) per axis;
/// hi = 0 on an axis: the whole axis. Its ghost cells on a cut carry the neighbour's metrics.
struct GridBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};
};

/// Node positions of one axis: uniform h inside [refine_lo, refine_hi], cells growing by
/// `stretch` outward. The stretched part is scaled by one common factor (<= 1) so that the last
/// node lands exactly on the bound; the uniform part uses h' = length / ceil(length / h) <= h.
/// Expects bounds that passed fluid::validate_grid (`axis` 0, 1, 2 is x, y, z); throws
/// InputError only for an axis of 1e8 cells or more.
std::vector<double> axis_nodes(double min, double max, double h, bool refine, double refine_lo,
                               double refine_hi, double stretch, int axis);

class Grid {
public:
  static constexpr int ghost_layers = 3;

  /// The grid of `options`, or only its `box` (InputError for a box outside the grid or thinner
  /// than ghost_layers cells).
  Grid(Geometry geometry, const GridOptions& options, const GridBox& box = {});

  Geometry geometry() const { return geometry_; }
  int dimensions() const { return dims_; }
  /// Interior cells per axis (1 on inactive axes) and ghost layers per axis (ghost_layers or 0).
  std::array<int, 3> cells_per_axis() const { return n_; }
  std::array<int, 3> ghosts() const { return g_; }
  /// Storage extents (interior + ghosts) and strides (x fastest).
  std::array<int, 3> storage_extent() const {
    return {n_[0] + 2 * g_[0], n_[1] + 2 * g_[1], n_[2] + 2 * g_[2]};
  }
  std::array<std::ptrdiff_t, 3> strides() const { return stride_; }
  std::size_t interior_cells() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }
  std::size_t storage_cells() const { return storage_; }
  /// The interior as a box of storage indices.
  IndexBox interior() const;

  /// Storage index of the cell with storage coordinates (i, j, k) (interior starts at ghosts()).
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i + stride_[1] * j + stride_[2] * k);
  }
  std::array<int, 3> coordinates(std::size_t cell) const;
  bool is_interior(std::size_t cell) const;
  /// A distributed run's box (design.md 6): whether a storage cell is a cell of the whole grid's
  /// interior (this box's, or a ghost on a side cut between boxes, which holds the neighbour's
  /// cell), and the box of those cells (the interior plus the ghost layers on the cut sides).
  /// On the whole grid the same as is_interior() and interior().
  bool is_global_interior(std::size_t cell) const;
  IndexBox held() const;

  /// Interior node coordinates of one axis (m): n + 1 values; a single 0 on an inactive axis.
  std::span<const double> nodes(int axis) const { return nodes_[axis]; }
  /// Cell centre, width (m) along an axis, by storage coordinate along that axis (ghosts too).
  double centre(int axis, int s) const { return centre_[axis][s]; }
  double width(int axis, int s) const { return width_[axis][s]; }
  std::array<double, 3> centre(std::size_t cell) const;
  /// Volume of a cell (m3; axisymmetric: per radian, r dx dr; 1D/2D per unit area/depth).
  double volume(std::size_t cell) const;
  /// Face area over cell volume (1/m) of the lower (side -1) or upper (side +1) face along axis.
  double face_weight(int axis, int s, int side) const {
    return side < 0 ? lo_weight_[axis][s] : hi_weight_[axis][s];
  }
  /// Face area of a cell's face (m2; per radian in axisymmetric).
  double face_area(std::size_t cell, int axis, int side) const;
  /// Axisymmetric source weight dx dr / V = 1/r of radial cell s (0 otherwise).
  double source_weight(int s) const { return source_[s]; }
  /// Per-axis metric arrays (by storage coordinate along the axis) for the operator's loops.
  std::span<const double> lo_weights(int axis) const { return lo_weight_[axis]; }
  std::span<const double> hi_weights(int axis) const { return hi_weight_[axis]; }
  std::span<const double> widths(int axis) const { return width_[axis]; }
  std::span<const double> source_weights() const { return source_; }
  /// Per-axis volume factors: volume(cell) = product over the axes of volume_factors(a)[s_a].
  std::span<const double> volume_factors(int axis) const { return volume_[axis]; }
  /// Factor from the computed domain to the full body: 2 pi (axisymmetric), 2 per symmetry plane
  /// (3D: 4 for the 90-degree slice), 1 otherwise.
  double full_domain_factor() const;
  /// The 3D symmetry planes (GridOptions::symmetry).
  SymmetryPlanes symmetry() const { return symmetry_; }
  /// Whether loops over this grid are worth running on several threads (>= 32768 cells).
  bool parallel() const { return interior_cells() >= 32768; }
  /// Smallest interior cell width over the active axes (m).
  double min_width() const;
  /// A box of the global grid: global index of the first interior cell, global cells per axis and
  /// global interior cell centres of an axis (m). The whole grid: offset 0.
  std::array<int, 3> offset() const { return offset_; }
  std::array<int, 3> global_cells_per_axis() const { return global_n_; }
  std::span<const double> global_centres(int axis) const { return global_centre_[axis]; }

private:
  /// Restricts the whole grid's arrays to `box`.
  void keep_box(const GridBox& box);

  Geometry geometry_;
  SymmetryPlanes symmetry_{};
  int dims_ = 1;
  std::array<int, 3> n_{1, 1, 1}, g_{0, 0, 0}, offset_{0, 0, 0}, global_n_{1, 1, 1};
  std::array<std::vector<double>, 3> global_centre_;
  std::array<std::ptrdiff_t, 3> stride_{1, 1, 1};
  std::size_t storage_ = 1;
  std::array<std::vector<double>, 3> nodes_, centre_, width_, lo_weight_, hi_weight_, volume_;
  std::vector<double> source_;
};

} // namespace shockfrac::fluid
