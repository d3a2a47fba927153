// Box decomposition: the factorization of the rank count with the least halo area.
#include "par/box_decomposition.hpp"

#include "core/error.hpp"

#include <fmt/format.h>
#include <limits>
#include <optional>

namespace shockfrac::par {
namespace {

constexpr const char* axis_name = "xyz";

// Every (d0, d1, d2) with d0 d1 d2 = ranks and d_a = 1 on the inactive axes, x fastest varying.
template <class Visit>
void factorizations(int ranks, int active_axes, Visit&& visit) {
  for (int d0 = ranks; d0 >= 1; --d0) {
    if (ranks % d0) continue;
    const int rest = ranks / d0;
    for (int d1 = rest; d1 >= 1; --d1) {
      if (rest % d1) continue;
      const std::array<int, 3> d{d0, d1, rest / d1};
      bool ok = true;
      for (int a = active_axes; a < 3; ++a) ok = ok && d[std::size_t(a)] == 1;
      if (ok) visit(d);
    }
  }
}

// Halo cells per layer: the area of the cuts.
double halo_area(const std::array<int, 3>& cells, const std::array<int, 3>& d) {
  double area = 0;
  for (std::size_t a = 0; a < 3; ++a)
    area += double(d[a] - 1) * double(cells[(a + 1) % 3]) * double(cells[(a + 2) % 3]);
  return area;
}

std::optional<std::array<int, 3>> best(const std::array<int, 3>& cells, int active_axes, int ranks,
                                       int min_cells) {
  std::optional<std::array<int, 3>> chosen;
  double least = std::numeric_limits<double>::max();
  factorizations(ranks, active_axes, [&](const std::array<int, 3>& d) {
    for (std::size_t a = 0; a < 3; ++a)
      if (d[a] > 1 && cells[a] / d[a] < min_cells) return;
    const double area = halo_area(cells, d);
    if (area < least) least = area, chosen = d;
  });
  return chosen;
}

} // namespace

std::array<int, 3> choose_box_dims(const std::array<int, 3>& cells, int active_axes, int ranks,
                                   int min_cells) {
  if (ranks < 1) throw InputError(fmt::format("ranks: {} (expected at least 1)", ranks));
  if (auto d = best(cells, active_axes, ranks, min_cells)) return *d;
  // Name the axis that the least-halo split (ignoring thickness) makes too thin.
  const std::array<int, 3> loose = *best(cells, active_axes, ranks, 0);
  std::size_t thin = 0;
  for (std::size_t a = 0; a < 3; ++a)
    if (loose[a] > 1 && cells[a] / loose[a] < min_cells) thin = a;
  int fits = ranks - 1;
  while (fits > 1 && !best(cells, active_axes, fits, min_cells)) --fits;
  throw InputError(fmt::format(
      "{} ranks: every box decomposition leaves a fluid box thinner than {} cells (the stencil's "
      "ghost layers); split {} x {} x {}, the grid's {} cells along {} give boxes of {} cells. "
      "Run on at most {} ranks, or refine the grid",
      ranks, min_cells, loose[0], loose[1], loose[2], cells[thin], axis_name[thin],
      cells[thin] / loose[thin], fits));
}

std::array<int, 2> box_range(int n, int parts, int index) {
  const int base = n / parts, extra = n % parts;
  const int first = index * base + (index < extra ? index : extra);
  return {first, first + base + (index < extra ? 1 : 0)};
}

} // namespace shockfrac::par
