// SlabShape from the grid; SlabWorkspace: padded arrays, in a fixed order, from one buffer.
#include "fluid/slab_workspace.hpp"

#include <utility>

namespace shockfrac::fluid {
namespace {

// Doubles an array of `count` takes: rounded up to 64 bytes, plus 64 bytes.
constexpr std::size_t padded(std::size_t count) {
  return (count + 7) / 8 * 8 + 8;
}

} // namespace

SlabShape::SlabShape(const Grid& grid, int first_row, int row_count)
    : dims(grid.dimensions()), nx(grid.cells_per_axis()[0]), j0(first_row), rows(row_count),
      ghosts(grid.ghosts()), strides(grid.strides()) {
  pitch = dims == 3 ? strides[1] : nx;
  span = int((rows - 1) * pitch + nx);
  y_span = std::size_t(rows * pitch + nx);
}

std::size_t SlabShape::workspace_doubles() const {
  const std::size_t n = std::size_t(span);
  return 5 * (padded(std::size_t(nx)) + padded(n + 1) + padded(y_span) + 4 * padded(n) +
              padded(n + 2) + padded(y_span + std::size_t(pitch)));
}

SlabWorkspace::SlabWorkspace(std::vector<double>& buffer, const SlabShape& shape) {
  double* next = buffer.data();
  auto take = [&](std::size_t count) {
    FieldRows rows;
    for (double*& p : rows) p = std::exchange(next, next + padded(count));
    return rows;
  };
  const std::size_t span = std::size_t(shape.span), pitch = std::size_t(shape.pitch);
  residual = take(std::size_t(shape.nx));
  x_flux = take(span + 1);
  y_flux = take(shape.y_span);
  outer_flux_lo = take(span);
  outer_flux_hi = take(span);
  x_slope = take(span + 2);
  y_slope = take(shape.y_span + pitch);
  outer_slope_lo = take(span);
  outer_slope_hi = take(span);
}

} // namespace shockfrac::fluid
