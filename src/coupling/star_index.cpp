// StarIndex: bin and coarse-cell indices of the stars, packed into one key per cell.
#include "coupling/star_index.hpp"

#include <cmath>

namespace shockfrac::coupling {

StarIndex::StarIndex(std::span<const InterfaceStar> stars, double bin) : bin_(bin) {
  for (std::size_t s = 0; s < stars.size(); ++s) {
    const auto b = bin_of(stars[s].point), c = coarse_cell_of(stars[s].point);
    bins_[pack(b[0], b[1], b[2])].push_back(std::uint32_t(s));
    coarse_[pack(c[0], c[1], c[2])].push_back(std::uint32_t(s));
    planar_ = planar_ && stars[s].point[2] == 0.0;
  }
}

StarIndex::Triple StarIndex::bin_of(const Vec3& x) const {
  return {std::int64_t(std::floor(x[0] / bin_)), std::int64_t(std::floor(x[1] / bin_)),
          std::int64_t(std::floor(x[2] / bin_))};
}

// From the bin indices, so that a coarse cell holds exactly max_ring^3 bins.
StarIndex::Triple StarIndex::coarse_cell_of(const Vec3& x) const {
  Triple c = bin_of(x);
  for (auto& b : c) b = (b >= 0 ? b : b - (max_ring - 1)) / max_ring; // floor division
  return c;
}

} // namespace shockfrac::coupling
