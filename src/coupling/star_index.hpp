// A spatial index of the interface stars for load transfer (physics.md 3.3): uniform bins about
// a fluid cell wide, and coarse cells of StarIndex::max_ring bins that tell at once whether any
// star lies within the largest search ring of a point.
#pragma once

#include "coupling/load_transfer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace shockfrac::coupling {

class StarIndex {
public:
  /// The largest search ring, in bins.
  static constexpr int max_ring = 8;

  /// `bin` (m): the bin size.
  StarIndex(std::span<const InterfaceStar> stars, double bin);

  /// Whether a coarse cell around x holds a star; without one, no star is within max_ring bins.
  bool any_near(const Vec3& x) const {
    return visit_coarse_cells(x, [](const std::vector<std::uint32_t>&) { return true; });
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
          if (const auto it = bins_.find(pack(b[0] + dx, b[1] + dy, b[2] + dz)); it != bins_.end())
            for (const std::uint32_t s : it->second) visit(s);
  }
  /// Calls visit(star index) for the stars of the coarse cells around x (every star within
  /// max_ring bins, and more).
  template <class Visit>
  void for_each_in_coarse_cells(const Vec3& x, Visit&& visit) const {
    visit_coarse_cells(x, [&](const std::vector<std::uint32_t>& cell) {
      for (const std::uint32_t s : cell) visit(s);
      return false;
    });
  }

private:
  using Key = std::uint64_t;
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
          if (const auto it = coarse_.find(pack(c[0] + dx, c[1] + dy, c[2] + dz));
              it != coarse_.end())
            if (visit(it->second)) return true;
    return false;
  }

  double bin_;
  bool planar_ = true; // (x, r) or (x, y) problems: every star at z = 0
  std::unordered_map<Key, std::vector<std::uint32_t>> bins_, coarse_;
};

} // namespace shockfrac::coupling
