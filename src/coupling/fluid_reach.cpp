// Opening of the fluid region by min_gap^d blocks (separable erosion and dilation) and a
// breadth-first flood fill from the far-field sides.
#include "coupling/fluid_reach.hpp"

#include <array>

namespace shockfrac::coupling {
namespace {

// Dense interior index of (i, j, k) and back.
struct Dense {
  std::array<int, 3> n;
  std::size_t at(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n[0]) * (std::size_t(j) + std::size_t(n[1]) * k);
  }
  std::size_t size() const { return std::size_t(n[0]) * n[1] * n[2]; }
};

// One pass along `axis` with window w: erode (every cell of [x, x + w) set) or dilate (some cell
// of (x - w, x] set), in place.
void window_pass(const Dense& d, int axis, int w, bool erode, std::vector<std::uint8_t>& f) {
  const std::array<std::size_t, 3> stride{1, std::size_t(d.n[0]),
                                          std::size_t(d.n[0]) * std::size_t(d.n[1])};
  const int len = d.n[axis];
  std::vector<std::uint8_t> line(static_cast<std::size_t>(len));
  for (int k = 0; k < d.n[2]; ++k)
    for (int j = 0; j < d.n[1]; ++j)
      for (int i = 0; i < d.n[0]; ++i) {
        const std::array<int, 3> ijk{i, j, k};
        if (ijk[axis] != 0) continue; // one pass per line along the axis
        const std::size_t start = d.at(i, j, k);
        for (int m = 0; m < len; ++m)
          line[std::size_t(m)] = f[start + std::size_t(m) * stride[axis]];
        for (int m = 0; m < len; ++m) {
          std::uint8_t v = erode ? 1 : 0;
          for (int o = 0; o < w; ++o) {
            const int q = erode ? m + o : m - o;
            const std::uint8_t x = (q >= 0 && q < len) ? line[std::size_t(q)] : 0;
            v = erode ? std::uint8_t(v & x) : std::uint8_t(v | x);
          }
          f[start + std::size_t(m) * stride[axis]] = v;
        }
      }
}

} // namespace

std::size_t close_unreachable_fluid(const Lattice& lattice, int min_gap,
                                    std::vector<std::uint8_t>& active) {
  const Dense d{lattice.cells()};
  const int dims = dimensions(lattice.geometry);
  std::vector<std::uint8_t> keep(d.size());
  for (int k = 0; k < d.n[2]; ++k)
    for (int j = 0; j < d.n[1]; ++j)
      for (int i = 0; i < d.n[0]; ++i) keep[d.at(i, j, k)] = active[lattice.index(i, j, k)];
  if (min_gap > 1) {
    for (int a = 0; a < dims; ++a) window_pass(d, a, min_gap, true, keep);
    for (int a = 0; a < dims; ++a) window_pass(d, a, min_gap, false, keep);
  }
  // Flood fill from the fluid cells on the far-field sides.
  const bool lower_y_far = lattice.geometry == Geometry::two_d;
  std::vector<std::size_t> queue;
  std::vector<std::uint8_t> reached(d.size(), 0);
  for (int k = 0; k < d.n[2]; ++k)
    for (int j = 0; j < d.n[1]; ++j)
      for (int i = 0; i < d.n[0]; ++i) {
        const bool side = i == 0 || i == d.n[0] - 1 ||
                          (dims >= 2 && (j == d.n[1] - 1 || (lower_y_far && j == 0))) ||
                          (dims == 3 && k == d.n[2] - 1);
        const std::size_t c = d.at(i, j, k);
        if (side && keep[c]) {
          reached[c] = 1;
          queue.push_back(c);
        }
      }
  if (!queue.empty()) {
    const std::array<std::size_t, 3> stride{1, std::size_t(d.n[0]),
                                            std::size_t(d.n[0]) * std::size_t(d.n[1])};
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t c = queue[head];
      std::array<int, 3> ijk{int(c % std::size_t(d.n[0])),
                             int((c / stride[1]) % std::size_t(d.n[1])), int(c / stride[2])};
      for (int a = 0; a < dims; ++a)
        for (int dir = -1; dir <= 1; dir += 2) {
          const int q = ijk[a] + dir;
          if (q < 0 || q >= d.n[a]) continue;
          const std::size_t nb = dir < 0 ? c - stride[a] : c + stride[a];
          if (keep[nb] && !reached[nb]) {
            reached[nb] = 1;
            queue.push_back(nb);
          }
        }
    }
    keep.swap(reached);
  }
  std::size_t closed = 0;
  for (int k = 0; k < d.n[2]; ++k)
    for (int j = 0; j < d.n[1]; ++j)
      for (int i = 0; i < d.n[0]; ++i) {
        std::uint8_t& a = active[lattice.index(i, j, k)];
        if (a && !keep[d.at(i, j, k)]) {
          a = 0;
          ++closed;
        }
      }
  return closed;
}

} // namespace shockfrac::coupling
