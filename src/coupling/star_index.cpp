// StarRows: stars sorted by cell, (k, j, i) order, behind dense rows; StarIndex: bins and coarse
// cells of the stars.
#include "coupling/star_index.hpp"

#include <cmath>

namespace shockfrac::coupling {

StarRows::StarRows(const std::vector<Triple>& cells) {
  if (cells.empty()) {
    row_first_.assign(1, 0);
    cell_start_.assign(1, 0);
    return;
  }
  std::array<std::int64_t, 3> hi = cells[0];
  lo_ = cells[0];
  for (const Triple& c : cells)
    for (int a = 1; a < 3; ++a) lo_[a] = std::min(lo_[a], c[a]), hi[a] = std::max(hi[a], c[a]);
  for (int a = 1; a < 3; ++a) extent_[a] = hi[a] - lo_[a] + 1;
  const std::size_t rows = std::size_t(extent_[1] * extent_[2]);
  auto row_of = [&](const Triple& c) {
    return std::size_t((c[2] - lo_[2]) * extent_[1] + (c[1] - lo_[1]));
  };
  // Stars by row (a counting sort, index order kept), then by i within each row (stable).
  std::vector<std::uint32_t> start(rows + 1, 0);
  for (const Triple& c : cells) ++start[row_of(c) + 1];
  for (std::size_t r = 0; r < rows; ++r) start[r + 1] += start[r];
  items_.resize(cells.size());
  std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
  for (std::size_t s = 0; s < cells.size(); ++s)
    items_[next[row_of(cells[s])]++] = std::uint32_t(s);
  row_first_.assign(rows + 1, 0);
  for (std::size_t r = 0; r < rows; ++r) {
    const auto first = items_.begin() + start[r], last = items_.begin() + start[r + 1];
    std::stable_sort(first, last,
                     [&](std::uint32_t a, std::uint32_t b) { return cells[a][0] < cells[b][0]; });
    for (auto it = first; it != last; ++it)
      if (it == first || cells[*it][0] != cells[*(it - 1)][0]) {
        cell_i_.push_back(cells[*it][0]);
        cell_start_.push_back(std::uint32_t(it - items_.begin()));
      }
    row_first_[r + 1] = std::uint32_t(cell_i_.size());
  }
  cell_start_.push_back(std::uint32_t(items_.size()));
}

namespace {
bool all_planar(std::span<const InterfaceStar> stars) {
  return std::all_of(stars.begin(), stars.end(),
                     [](const InterfaceStar& s) { return s.point[2] == 0.0; });
}
} // namespace

StarIndex::StarIndex(std::span<const InterfaceStar> stars, double bin)
    : bin_(bin), planar_(all_planar(stars)), star_bin_(cells_of(stars, false)), bins_(star_bin_),
      coarse_(cells_of(stars, true)) {}

bool StarIndex::indexes(std::span<const InterfaceStar> stars, double bin) const {
  if (bin != bin_ || stars.size() != star_bin_.size() || all_planar(stars) != planar_) return false;
  for (std::size_t s = 0; s < stars.size(); ++s) // the coarse cells follow from the bins
    if (bin_of(stars[s].point) != star_bin_[s]) return false;
  return true;
}

std::vector<StarIndex::Triple> StarIndex::cells_of(std::span<const InterfaceStar> stars,
                                                   bool coarse) const {
  std::vector<Triple> out(stars.size());
  for (std::size_t s = 0; s < stars.size(); ++s)
    out[s] = coarse ? coarse_cell_of(stars[s].point) : bin_of(stars[s].point);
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
