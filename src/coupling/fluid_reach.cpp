// Opening of the fluid region by min_gap^d blocks (separable erosion and dilation on the lattice
// padded with water or its mirror image) and a breadth-first flood fill from the far-field sides,
// both on the box of the inactive cells grown by one cell: outside it every cell is fluid, kept
// by the opening and reached from the far field, so the box's faces inside the lattice are
// reached too (the same result as on the whole lattice, at the cost of the body's box).
#include "coupling/fluid_reach.hpp"

#include <algorithm>
#include <array>

namespace shockfrac::coupling {
namespace {

// Dense index of (i, j, k) on a box of n cells per axis.
struct Dense {
  std::array<int, 3> n;
  std::size_t at(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n[0]) * (std::size_t(j) + std::size_t(n[1]) * k);
  }
  std::size_t size() const { return std::size_t(n[0]) * n[1] * n[2]; }
};

// One pass along `axis` with window w: erode (every cell of [x, x + w) set) or dilate (some cell
// of (x - w, x] set), in place; cells beyond the box count as unset.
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

// A box of lattice cells [lo, hi).
struct Box {
  std::array<int, 3> lo{}, hi{};
  Dense dense() const { return {{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}}; }
  bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
};

// The box of the inactive cells grown by one cell per side (clipped to the lattice); empty
// when every cell is active.
Box inactive_box(const Lattice& lattice, const std::vector<std::uint8_t>& active) {
  const auto n = lattice.cells();
  Box b{n, {0, 0, 0}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (!active[lattice.index(i, j, k)]) {
          const std::array<int, 3> c{i, j, k};
          for (int a = 0; a < 3; ++a)
            b.lo[a] = std::min(b.lo[a], c[a]), b.hi[a] = std::max(b.hi[a], c[a] + 1);
        }
  if (b.empty()) return b;
  for (int a = 0; a < 3; ++a)
    b.lo[a] = std::max(0, b.lo[a] - 1), b.hi[a] = std::min(n[a], b.hi[a] + 1);
  return b;
}

// Whether the lower (upper = false) or upper lattice side along `axis` is far field: not the
// axis or a symmetry plane (lower y in axisymmetric, the declared planes in 3D).
bool far_field_side(const Lattice& lattice, int axis, bool upper) {
  return upper || !lower_side_is_symmetry(lattice.geometry, lattice.symmetry, axis);
}

// The opening of the fluid cells of `box` by blocks of w cells per axis, on the box padded by
// w - 1 cells per side: the lattice's cells, water beyond a far-field side, the mirror image
// beyond the axis or a symmetry plane, so that the sides close nothing.
std::vector<std::uint8_t> opened(const Lattice& lattice, const std::vector<std::uint8_t>& active,
                                 const Box& box, int w) {
  const auto n = lattice.cells();
  const int dims = dimensions(lattice.geometry), pad = w - 1;
  const Dense d = box.dense();
  Dense p = d;
  for (int a = 0; a < dims; ++a) p.n[a] += 2 * pad;
  std::vector<std::uint8_t> f(p.size());
  for (int k = 0; k < p.n[2]; ++k)
    for (int j = 0; j < p.n[1]; ++j)
      for (int i = 0; i < p.n[0]; ++i) {
        std::array<int, 3> c{i, j, k};
        bool water = false;
        for (int a = 0; a < dims; ++a) {
          c[a] += box.lo[a] - pad;
          if (c[a] < 0 && !far_field_side(lattice, a, false)) c[a] = -1 - c[a];
          if (c[a] < 0 || c[a] >= n[a]) water = true;
        }
        f[p.at(i, j, k)] = water ? 1 : active[lattice.index(c[0], c[1], c[2])];
      }
  for (int a = 0; a < dims; ++a) window_pass(p, a, w, true, f);
  for (int a = 0; a < dims; ++a) window_pass(p, a, w, false, f);
  std::vector<std::uint8_t> out(d.size());
  for (int k = 0; k < d.n[2]; ++k)
    for (int j = 0; j < d.n[1]; ++j)
      for (int i = 0; i < d.n[0]; ++i) {
        const int pi = i + pad, pj = dims >= 2 ? j + pad : j, pk = dims == 3 ? k + pad : k;
        out[d.at(i, j, k)] = f[p.at(pi, pj, pk)];
      }
  return out;
}

// The cells of `fluid` (the cells of `box`) that a face-connected path of fluid cells joins to a
// far-field side or to the lattice outside the box (all of `fluid` when no such cell lies on the
// box's faces).
std::vector<std::uint8_t> reached_from_far_field(const Lattice& lattice, const Box& box,
                                                 const std::vector<std::uint8_t>& fluid) {
  const auto n = lattice.cells();
  const int dims = dimensions(lattice.geometry);
  const Dense d = box.dense();
  // Per axis and side: whether the box's face there is a seed (inside the lattice or far field).
  std::array<std::array<bool, 2>, 3> seed{};
  for (int a = 0; a < dims; ++a) {
    seed[a][0] = box.lo[a] > 0 || far_field_side(lattice, a, false);
    seed[a][1] = box.hi[a] < n[a] || far_field_side(lattice, a, true);
  }
  std::vector<std::size_t> queue;
  std::vector<std::uint8_t> reached(d.size(), 0);
  for (int k = 0; k < d.n[2]; ++k)
    for (int j = 0; j < d.n[1]; ++j)
      for (int i = 0; i < d.n[0]; ++i) {
        const std::array<int, 3> c{i, j, k};
        bool side = false;
        for (int a = 0; a < dims; ++a)
          side = side || (c[a] == 0 && seed[a][0]) || (c[a] == d.n[a] - 1 && seed[a][1]);
        const std::size_t at = d.at(i, j, k);
        if (side && fluid[at]) {
          reached[at] = 1;
          queue.push_back(at);
        }
      }
  if (queue.empty()) return fluid;
  const std::array<std::size_t, 3> stride{1, std::size_t(d.n[0]),
                                          std::size_t(d.n[0]) * std::size_t(d.n[1])};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t c = queue[head];
    const std::array<int, 3> ijk{int(c % stride[1]), int((c / stride[1]) % std::size_t(d.n[1])),
                                 int(c / stride[2])};
    for (int a = 0; a < dims; ++a)
      for (int dir = -1; dir <= 1; dir += 2) {
        const int q = ijk[a] + dir;
        if (q < 0 || q >= d.n[a]) continue;
        const std::size_t nb = dir < 0 ? c - stride[a] : c + stride[a];
        if (fluid[nb] && !reached[nb]) {
          reached[nb] = 1;
          queue.push_back(nb);
        }
      }
  }
  return reached;
}

} // namespace

std::size_t close_unreachable_fluid(const Lattice& lattice, int min_gap,
                                    std::vector<std::uint8_t>& active) {
  const Box box = inactive_box(lattice, active);
  if (box.empty()) return 0; // all fluid: every cell is in a block and reached
  const Dense d = box.dense();
  auto cell = [&](int i, int j, int k) -> std::uint8_t& {
    return active[lattice.index(box.lo[0] + i, box.lo[1] + j, box.lo[2] + k)];
  };
  std::vector<std::uint8_t> keep(d.size());
  if (min_gap > 1) {
    keep = opened(lattice, active, box, min_gap);
  } else {
    for (int k = 0; k < d.n[2]; ++k)
      for (int j = 0; j < d.n[1]; ++j)
        for (int i = 0; i < d.n[0]; ++i) keep[d.at(i, j, k)] = cell(i, j, k);
  }
  keep = reached_from_far_field(lattice, box, keep);
  std::size_t closed = 0;
  for (int k = 0; k < d.n[2]; ++k)
    for (int j = 0; j < d.n[1]; ++j)
      for (int i = 0; i < d.n[0]; ++i) {
        std::uint8_t& a = cell(i, j, k);
        if (a && !keep[d.at(i, j, k)]) {
          a = 0;
          ++closed;
        }
      }
  return closed;
}

} // namespace shockfrac::coupling
