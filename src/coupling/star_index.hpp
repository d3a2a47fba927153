// A spatial index of the interface stars for load transfer (physics.md 3.3): uniform bins about
// a fluid cell wide, and coarse cells of StarIndex::max_ring bins that tell at once whether any
// star lies within the largest search ring of a point. Each holds its stars in index order
// (CSR, as solid/point_locator), found by its packed index triple in an open-addressing table.
#pragma once

#include "coupling/load_transfer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::coupling {

/// Stars grouped by a 64-bit cell key (any value but ~0): cell -> its stars in index order.
class StarCells {
public:
  using Key = std::uint64_t;
  /// keys[s]: the cell of star s.
  explicit StarCells(const std::vector<Key>& keys);
  /// The stars of the cell `key` (empty when it has none).
  std::span<const std::uint32_t> find(Key key) const {
    for (std::size_t slot = hash(key);; slot = (slot + 1) & mask_) {
      if (slot_key_[slot] == key)
        return {items_.data() + start_[slot_cell_[slot]],
                start_[slot_cell_[slot] + 1] - start_[slot_cell_[slot]]};
      if (slot_key_[slot] == empty) return {};
    }
  }

private:
  static constexpr Key empty = ~Key(0);
  std::size_t hash(Key key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  int shift_ = 63;
  std::size_t mask_ = 1;
  std::vector<Key> slot_key_;                // open addressing, linear probing; `empty` where free
  std::vector<std::uint32_t> slot_cell_;     // the cell of a slot
  std::vector<std::uint32_t> start_, items_; // CSR: cell -> stars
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
        for (int dx = -ring; dx <= ring; ++dx)
          for (const std::uint32_t s : bins_.find(pack(b[0] + dx, b[1] + dy, b[2] + dz))) visit(s);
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
  using Key = StarCells::Key;
  using Triple = std::array<std::int64_t, 3>;
  Triple bin_of(const Vec3& x) const;
  Triple coarse_cell_of(const Vec3& x) const;
  // The index triple in one key, 21 bits per axis: distinct cells never share a key (a lossy
  // hash would sum a cell's stars twice when two cells of a ring collide).
  static Key pack(std::int64_t i, std::int64_t j, std::int64_t k) {
    constexpr std::int64_t half = std::int64_t(1) << 20;
    auto field = [](std::int64_t v) {
      return Key(std::clamp(v + half, std::int64_t(0), 2 * half - 1));
    };
    return (field(i) << 42) | (field(j) << 21) | field(k);
  }

  // Calls visit(stars of a cell) for the 3 x 3 (x 3 unless planar) coarse cells around x until
  // it returns true; whether one did.
  template <class Visit>
  bool visit_coarse_cells(const Vec3& x, Visit&& visit) const {
    const int zr = planar_ ? 0 : 1;
    const auto c = coarse_cell_of(x);
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (const auto cell = coarse_.find(pack(c[0] + dx, c[1] + dy, c[2] + dz)); !cell.empty())
            if (visit(cell)) return true;
    return false;
  }

  // The bin (or coarse-cell) key of every star.
  std::vector<Key> keys(std::span<const InterfaceStar> stars, bool coarse) const;

  double bin_;
  bool planar_ = true;        // (x, r) or (x, y) problems: every star at z = 0
  std::vector<Key> bin_keys_; // the bin of every star
  StarCells bins_, coarse_;
};

} // namespace shockfrac::coupling
