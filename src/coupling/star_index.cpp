// StarCells: CSR cells behind an open-addressing table; StarIndex: the bin and coarse-cell keys.
#include "coupling/star_index.hpp"

#include <cmath>

namespace shockfrac::coupling {

StarCells::StarCells(const std::vector<Key>& keys) {
  std::size_t capacity = 2;
  while (capacity < 2 * keys.size()) capacity *= 2; // at most half full
  mask_ = capacity - 1;
  shift_ = 64 - int(std::log2(double(capacity)));
  slot_key_.assign(capacity, empty);
  slot_cell_.assign(capacity, 0);
  std::vector<std::uint32_t> cell_of(keys.size()), count;
  for (std::size_t s = 0; s < keys.size(); ++s) {
    std::size_t slot = hash(keys[s]);
    while (slot_key_[slot] != empty && slot_key_[slot] != keys[s]) slot = (slot + 1) & mask_;
    if (slot_key_[slot] == empty) {
      slot_key_[slot] = keys[s];
      slot_cell_[slot] = std::uint32_t(count.size());
      count.push_back(0);
    }
    cell_of[s] = slot_cell_[slot];
    ++count[cell_of[s]];
  }
  start_.assign(count.size() + 1, 0);
  for (std::size_t c = 0; c < count.size(); ++c) start_[c + 1] = start_[c] + count[c];
  items_.resize(keys.size());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::size_t s = 0; s < keys.size(); ++s) items_[next[cell_of[s]]++] = std::uint32_t(s);
}

namespace {
bool all_planar(std::span<const InterfaceStar> stars) {
  return std::all_of(stars.begin(), stars.end(),
                     [](const InterfaceStar& s) { return s.point[2] == 0.0; });
}
} // namespace

StarIndex::StarIndex(std::span<const InterfaceStar> stars, double bin)
    : bin_(bin), planar_(all_planar(stars)), bin_keys_(keys(stars, false)), bins_(bin_keys_),
      coarse_(keys(stars, true)) {}

bool StarIndex::indexes(std::span<const InterfaceStar> stars, double bin) const {
  if (bin != bin_ || stars.size() != bin_keys_.size() || all_planar(stars) != planar_) return false;
  for (std::size_t s = 0; s < stars.size(); ++s) { // the coarse cells follow from the bins
    const auto b = bin_of(stars[s].point);
    if (pack(b[0], b[1], b[2]) != bin_keys_[s]) return false;
  }
  return true;
}

std::vector<StarIndex::Key> StarIndex::keys(std::span<const InterfaceStar> stars,
                                            bool coarse) const {
  std::vector<Key> out(stars.size());
  for (std::size_t s = 0; s < stars.size(); ++s) {
    const auto c = coarse ? coarse_cell_of(stars[s].point) : bin_of(stars[s].point);
    out[s] = pack(c[0], c[1], c[2]);
  }
  return out;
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
