// The Intersector's distributed parts (design.md 6). The solid is replicated, so every rank sees
// the whole wetted surface and the ray parity of any cell is the one-rank parity. The closing
// (fluid_reach.hpp) is not local: every rank runs it on the same box, the whole grid's inactive
// cells grown by one (from the ranks' minima), cast on the global centres and started at the
// axis or a symmetry plane where one is, so that its mirror and seeds are the whole grid's. Its
// flags are then the one-rank flags, without a message beyond the box's six numbers.
#include "coupling/fluid_reach.hpp"
#include "coupling/intersector.hpp"

#include <algorithm>
#include <limits>

namespace shockfrac::coupling {

std::size_t Intersector::close_across_ranks(const Surface& s) {
  const Lattice& l = lattice_;
  const auto n = l.cells();
  const int dims = dimensions(l.geometry);
  // The box of the inactive cells (global indices; upper bounds negated for one minimum).
  const double none = std::numeric_limits<double>::max();
  std::vector<double> box{none, none, none, none, none, none};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (!active_[l.index(i, j, k)]) {
          const std::array<int, 3> c{i, j, k};
          for (int a = 0; a < 3; ++a) {
            box[std::size_t(a)] = std::min(box[std::size_t(a)], double(l.first[a] + c[a]));
            box[std::size_t(3 + a)] = std::min(box[std::size_t(3 + a)], -double(l.first[a] + c[a]));
          }
        }
  ranks_->min(box);
  if (box[0] == none) return 0; // no inactive cell on any rank
  // The closing's box grown by one, from the axis or a symmetry plane where the grid has one.
  std::array<int, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::array<std::vector<double>, 3> centres;
  for (int a = 0; a < 3; ++a) {
    if (a >= dims) {
      centres[std::size_t(a)] = {0.0};
      continue;
    }
    const auto& g = l.global_centre[std::size_t(a)];
    lo[a] = lower_side_is_symmetry(l.geometry, l.symmetry, a) ? 0 : std::max(0, int(box[a]) - 1);
    hi[a] = std::min(int(g.size()), int(-box[std::size_t(3 + a)]) + 2);
    centres[std::size_t(a)].assign(g.begin() + lo[a], g.begin() + hi[a]);
  }
  Lattice region = Lattice::dense(l.geometry, std::move(centres));
  region.symmetry = l.symmetry;
  std::vector<std::uint8_t> flags(region.storage, 1);
  cast_rays(region, s, 0, &flags, nullptr);
  const std::size_t closed = close_unreachable_fluid(region, min_gap_cells_, flags);
  // This lattice's cells inside the region take its flags (outside it every cell is fluid).
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::array<int, 3> c{l.first[0] + i - lo[0], l.first[1] + j - lo[1],
                                   l.first[2] + k - lo[2]};
        const auto rn = region.cells();
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside = inside && c[a] >= 0 && c[a] < rn[a];
        if (inside) active_[l.index(i, j, k)] = flags[region.index(c[0], c[1], c[2])];
      }
  return closed;
}

void Intersector::keep_own_faces(std::size_t edge_faces) {
  const Lattice& l = lattice_;
  std::array<double, 3> whole{};
  for (int a = 0; a < 3; ++a)
    whole[std::size_t(a)] =
        double(std::max<std::size_t>(1, l.global_centre[std::size_t(a)].size()));
  const double cells = whole[0] * whole[1] * whole[2];
  std::vector<InterfaceCrossing> kept;
  order_.clear();
  for (std::size_t m = 0; m < faces_.size(); ++m) {
    const InterfaceCrossing& f = faces_[m];
    std::array<double, 3> lower{}; // global indices of the pair's lower cell
    bool own = true;
    const std::size_t low = f.side > 0 ? f.fluid_cell : f.inactive_cell;
    for (int a = 0; a < 3; ++a) {
      const int li = l.axis_index(f.fluid_cell, a);
      own = own && li >= l.own_lo[a] && li < l.own_hi[a];
      lower[std::size_t(a)] = l.first[a] + l.axis_index(low, a);
    }
    if (!own) continue;
    // One rank's order: the crossed edges by axis, row (the other two axes, the next one
    // fastest) and cell along the axis; then the faces without an edge of their own, by their
    // lower cell (x fastest) and axis (Intersector::build_interface).
    double key = 0;
    if (m < edge_faces) {
      const int a = f.axis, b = (a + 1) % 3, c = (a + 2) % 3;
      key = ((a * whole[std::size_t(c)] + lower[std::size_t(c)]) * whole[std::size_t(b)] +
             lower[std::size_t(b)]) *
                whole[std::size_t(a)] +
            lower[std::size_t(a)];
    } else {
      key = 3 * cells + 3 * (lower[0] + whole[0] * (lower[1] + whole[1] * lower[2])) + f.axis;
    }
    kept.push_back(f);
    order_.push_back(key);
  }
  faces_ = std::move(kept);
}

} // namespace shockfrac::coupling
