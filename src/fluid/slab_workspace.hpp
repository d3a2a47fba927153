// The slab of the finite-volume sweep (fv_operator.cpp): which cells it covers, and its named
// rows of face fluxes, limited slopes and the residual (five fields each), carved out of one
// per-thread buffer. A slab is one x-row in 1D and 2D; in 3D a block of y-rows of one z-plane.
#pragma once

#include "fluid/grid.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace shockfrac::fluid {

/// Rows of the five fields (storage order): rows[field][m].
using FieldRows = std::array<double*, 5>;

/// The same rows from entry `count` on.
inline FieldRows shifted(const FieldRows& rows, std::ptrdiff_t count) {
  FieldRows out;
  for (int q = 0; q < 5; ++q) out[q] = rows[q] + count;
  return out;
}

/// The y-rows j0 .. j0 + rows - 1 of every slab (3D; else the one row). The kernels run once
/// per slab over the storage range of its rows: in 3D they lie one y-stride (`pitch`) apart and
/// the values computed for the x ghosts in between are not used.
struct SlabShape {
  SlabShape(const Grid& grid, int j0, int rows);

  int dims = 1, nx = 0, j0 = 0, rows = 1;
  std::array<int, 3> ghosts{};
  std::array<std::ptrdiff_t, 3> strides{};
  std::ptrdiff_t pitch = 0; // storage distance of consecutive rows
  int span = 0;             // cells covering the rows: (rows - 1) pitch + nx
  std::size_t y_span = 0;   // 3D: the y faces below rows 0 .. rows, rows pitch + nx

  /// Storage index of the first interior cell of row r of slab s (s may be one past the end).
  std::ptrdiff_t row_start(int s, int r) const {
    if (dims == 1) return ghosts[0];
    if (dims == 2) return ghosts[0] + strides[1] * (ghosts[1] + s);
    return ghosts[0] + strides[1] * (ghosts[1] + j0 + r) + strides[2] * (ghosts[2] + s);
  }
  /// Doubles a SlabWorkspace of this shape takes.
  std::size_t workspace_doubles() const;
};

/// The rows of one slab sweep. Each array is padded to 64 bytes plus 64, so that arrays of a
/// power-of-two size do not all map to the same L1 cache sets.
struct SlabWorkspace {
  /// Carves the rows out of `buffer` (at least shape.workspace_doubles() long).
  SlabWorkspace(std::vector<double>& buffer, const SlabShape& shape);

  FieldRows residual;       // one row's dU/dt (nx)
  FieldRows x_flux;         // x faces, face m below cell m (span + 1)
  FieldRows y_flux;         // 3D: y faces, face m below cell m (y_span)
  FieldRows outer_flux_lo;  // faces between the slab below and this one (span)
  FieldRows outer_flux_hi;  // faces between this slab and the next (span)
  FieldRows x_slope;        // x slopes of cells -1 .. span (span + 2)
  FieldRows y_slope;        // 3D: y slopes of rows -1 .. rows (y_span + pitch)
  FieldRows outer_slope_lo; // outer-axis slopes of the cells of the slab below (span)
  FieldRows outer_slope_hi; // outer-axis slopes of the cells of this slab (span)
};

} // namespace shockfrac::fluid
