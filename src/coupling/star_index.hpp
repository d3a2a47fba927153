// A spatial index of the interface stars for load transfer (physics.md 3.3): uniform bins about
// a fluid cell wide, and coarse cells of StarIndex::max_ring bins that tell at once whether any
// star lies within the largest search ring of a point. Each holds its stars in index order
// (CSR, as solid/point_locator), the cells of a row along x next to each other, so that a ring's
// row of cells is one contiguous run.
#pragma once

#include "coupling/load_transfer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::coupling {

/// Stars grouped by cell (an index triple): the stars of a run of cells along x, (i0 .. i1, j, k),
/// lie contiguously, cell by cell, each cell's in index order. Rows (j, k) are dense over the
/// stars' bounding box in y and z; a row lists its occupied cells by ascending i.
class StarRows {
public:
  using Triple = std::array<std::int64_t, 3>;
  /// cells[s]: the cell of star s.
  explicit StarRows(const std::vector<Triple>& cells);
  /// The stars of cells (i0 .. i1, j, k), i0 <= i1 (empty when they have none).
  std::span<const std::uint32_t> run(std::int64_t i0, std::int64_t i1, std::int64_t j,
                                     std::int64_t k) const {
    const std::int64_t jr = j - lo_[1], kr = k - lo_[2];
    if (jr < 0 || jr >= extent_[1] || kr < 0 || kr >= extent_[2]) return {};
    const std::size_t row = std::size_t(kr * extent_[1] + jr);
    const auto first = cell_i_.begin() + row_first_[row];
    const auto last = cell_i_.begin() + row_first_[row + 1];
    const auto a = std::lower_bound(first, last, i0), b = std::upper_bound(a, last, i1);
    const std::uint32_t begin = cell_start_[std::size_t(a - cell_i_.begin())];
    const std::uint32_t end = cell_start_[std::size_t(b - cell_i_.begin())];
    return {items_.data() + begin, end - begin};
  }

private:
  std::array<std::int64_t, 3> lo_{}, extent_{}; // the rows' box (lo_[0], extent_[0] unused)
  std::vector<std::uint32_t> row_first_;        // row -> its first occupied cell (rows + 1)
  std::vector<std::int64_t> cell_i_;            // occupied cells in (k, j, i) order: their i
  std::vector<std::uint32_t> cell_start_;       // occupied cell -> its first item (cells + 1)
  std::vector<std::uint32_t> items_;            // star indices, cell by cell
};

class StarIndex {
public:
  /// The largest search ring, in bins.
  static constexpr int max_ring = 8;

  /// `bin` (m): the bin size.
  StarIndex(std::span<const InterfaceStar> stars, double bin);
  /// Whether StarIndex(stars, bin) would equal this one: the same bin size and every star in
  /// the same bin as here (stars that moved within their bins), in the same order.
  bool indexes(std::span<const InterfaceStar> stars, double bin) const;

  /// Whether a coarse cell around x holds a star; without one, no star is within max_ring bins.
  bool any_near(const Vec3& x) const {
    return visit_coarse_cells(x, [](std::span<const std::uint32_t>) { return true; });
  }
  /// Calls visit(star index) for the stars of the bins within `ring` bins of x's bin (along z
  /// too, unless every star and x lie at z = 0), bin by bin, z slowest.
  template <class Visit>
  void for_each_in_ring(const Vec3& x, int ring, Visit&& visit) const {
    const int zring = planar_ && x[2] == 0.0 ? 0 : ring;
    const auto b = bin_of(x);
    for (int dz = -zring; dz <= zring; ++dz)
      for (int dy = -ring; dy <= ring; ++dy)
        for (const std::uint32_t s : bins_.run(b[0] - ring, b[0] + ring, b[1] + dy, b[2] + dz))
          visit(s);
  }
  /// Calls visit(star index) for the stars of the coarse cells around x (every star within
  /// max_ring bins, and more).
  template <class Visit>
  void for_each_in_coarse_cells(const Vec3& x, Visit&& visit) const {
    visit_coarse_cells(x, [&](std::span<const std::uint32_t> cell) {
      for (const std::uint32_t s : cell) visit(s);
      return false;
    });
  }

private:
  using Triple = StarRows::Triple;
  Triple bin_of(const Vec3& x) const;
  Triple coarse_cell_of(const Vec3& x) const;

  // Calls visit(stars of a run of cells along x) for the 3 x 3 (x 3 unless planar) coarse cells
  // around x, a run per (dy, dz), until it returns true; whether one did.
  template <class Visit>
  bool visit_coarse_cells(const Vec3& x, Visit&& visit) const {
    const int zr = planar_ ? 0 : 1;
    const auto c = coarse_cell_of(x);
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        if (const auto run = coarse_.run(c[0] - 1, c[0] + 1, c[1] + dy, c[2] + dz); !run.empty())
          if (visit(run)) return true;
    return false;
  }

  // The bin (or coarse cell) of every star.
  std::vector<Triple> cells_of(std::span<const InterfaceStar> stars, bool coarse) const;

  double bin_;
  bool planar_ = true;           // (x, r) or (x, y) problems: every star at z = 0
  std::vector<Triple> star_bin_; // the bin of every star
  StarRows bins_, coarse_;
};

} // namespace shockfrac::coupling
