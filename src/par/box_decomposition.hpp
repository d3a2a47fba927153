// The box decomposition of a Cartesian grid over ranks (design.md 6): how many boxes per axis,
// and which cells each box owns.
#pragma once

#include <array>

namespace shockfrac::par {

/// Boxes per axis for `ranks` ranks over a grid of `cells` cells per axis (the first
/// `active_axes` axes may be split). Among the factorizations whose boxes are all at least
/// `min_cells` thick, the one with the smallest halo area (the fewest cells sent per exchange);
/// ties go to more boxes along x. Throws InputError naming the rank count and the axis when
/// every factorization leaves a box thinner than min_cells.
std::array<int, 3> choose_box_dims(const std::array<int, 3>& cells, int active_axes, int ranks,
                                   int min_cells);

/// The cells [first, last) of box `index` of `parts` boxes along an axis of n cells: equal
/// counts, the first n % parts boxes one cell more.
std::array<int, 2> box_range(int n, int parts, int index);

} // namespace shockfrac::par
