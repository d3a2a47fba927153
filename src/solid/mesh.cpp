// Mesh topology: outward face ordering, boundary extraction, face adjacency, locality ordering.
#include "solid/mesh.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <numeric>

namespace shockfrac::solid {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm2(const Vec3& a) {
  return dot(a, a);
}

constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

std::uint64_t spread_bits(std::uint64_t v) { // 21 bits -> every third bit
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

} // namespace

std::string_view to_string(FaceTag t) {
  switch (t) {
  case FaceTag::wetted:
    return "wetted";
  case FaceTag::proximal:
    return "proximal";
  case FaceTag::distal:
    return "distal";
  case FaceTag::lateral:
    return "lateral";
  case FaceTag::exposed:
    return "exposed";
  case FaceTag::symmetry_y:
    return "symmetry_y";
  case FaceTag::symmetry_z:
    return "symmetry_z";
  case FaceTag::axis:
    return "axis";
  }
  return "?";
}

std::optional<FaceTag> parse_face_tag(std::string_view name) {
  for (auto t : {FaceTag::wetted, FaceTag::proximal, FaceTag::distal, FaceTag::lateral,
                 FaceTag::exposed, FaceTag::symmetry_y, FaceTag::symmetry_z, FaceTag::axis})
    if (to_string(t) == name) return t;
  return std::nullopt;
}

std::array<std::uint32_t, 3> element_face(const Mesh& m, std::size_t e, int f) {
  switch (m.type) {
  case ElementType::bar2:
    return {m.node(e, f), none, none};
  case ElementType::tri3:
    return {m.node(e, f), m.node(e, (f + 1) % 3), none};
  case ElementType::tet4: {
    static constexpr int local[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    return {m.node(e, local[f][0]), m.node(e, local[f][1]), m.node(e, local[f][2])};
  }
  }
  return {none, none, none};
}

double signed_measure(const Mesh& m, std::size_t e) {
  const auto& x0 = m.nodes[m.node(e, 0)];
  const auto& x1 = m.nodes[m.node(e, 1)];
  switch (m.type) {
  case ElementType::bar2:
    return x1[0] - x0[0];
  case ElementType::tri3: {
    const auto& x2 = m.nodes[m.node(e, 2)];
    return 0.5 * ((x1[0] - x0[0]) * (x2[1] - x0[1]) - (x2[0] - x0[0]) * (x1[1] - x0[1]));
  }
  case ElementType::tet4: {
    const auto& x2 = m.nodes[m.node(e, 2)];
    const auto& x3 = m.nodes[m.node(e, 3)];
    return dot(sub(x1, x0), cross(sub(x2, x0), sub(x3, x0))) / 6.0;
  }
  }
  return 0.0;
}

double element_quality(const Mesh& m, std::size_t e) {
  const int n = nodes_per_element(m.type);
  if (m.type == ElementType::bar2) return 1.0;
  double sum_l2 = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      sum_l2 += norm2(sub(m.nodes[m.node(e, a)], m.nodes[m.node(e, b)]));
  const double v = signed_measure(m, e);
  if (v <= 0.0 || sum_l2 <= 0.0) return 0.0;
  if (m.type == ElementType::tri3) return 4.0 * std::sqrt(3.0) * v / sum_l2;
  return 12.0 * std::pow(3.0 * v, 2.0 / 3.0) / sum_l2;
}

void build_adjacency(Mesh& m) {
  const int nf = faces_per_element(m.type);
  const std::size_t ne = m.elements();
  struct Entry {
    std::array<std::uint32_t, 3> key;
    std::uint32_t element;
    std::uint8_t local;
  };
  std::vector<Entry> entries;
  entries.reserve(ne * nf);
  for (std::size_t e = 0; e < ne; ++e)
    for (int f = 0; f < nf; ++f) {
      auto key = element_face(m, e, f);
      std::sort(key.begin(), key.end());
      entries.push_back({key, static_cast<std::uint32_t>(e), static_cast<std::uint8_t>(f)});
    }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.element < b.element;
  });
  m.adjacency.assign(ne * nf, 0);
  m.faces.clear();
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    if (j - i > 2)
      throw InputError(fmt::format("solid mesh: a face is shared by {} elements (element {}); the "
                                   "mesh is not a manifold",
                                   j - i, entries[i].element));
    const auto& a = entries[i];
    if (j - i == 2) {
      const auto& b = entries[i + 1];
      m.adjacency[a.element * nf + a.local] = static_cast<std::int32_t>(b.element);
      m.adjacency[b.element * nf + b.local] = static_cast<std::int32_t>(a.element);
    } else {
      m.adjacency[a.element * nf + a.local] = -1 - static_cast<std::int32_t>(m.faces.size());
      m.faces.push_back({element_face(m, a.element, a.local), a.element, a.local, FaceTag::wetted});
    }
    i = j;
  }
}

std::vector<std::uint32_t> reorder_for_locality(Mesh& m) {
  const std::size_t nn = m.nodes.size();
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& x : m.nodes)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  double span = 0.0;
  for (int k = 0; k < 3; ++k) span = std::max(span, hi[k] - lo[k]);
  const double scale = span > 0.0 ? 2097151.0 / span : 0.0;
  auto key = [&](const Vec3& x) {
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k)
      code |= spread_bits(static_cast<std::uint64_t>((x[k] - lo[k]) * scale)) << k;
    return code;
  };
  std::vector<std::uint64_t> node_key(nn);
  for (std::size_t i = 0; i < nn; ++i) node_key[i] = key(m.nodes[i]);
  std::vector<std::uint32_t> order(nn);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return node_key[a] < node_key[b]; });
  std::vector<std::uint32_t> new_index(nn);
  std::vector<Vec3> nodes(nn);
  for (std::size_t i = 0; i < nn; ++i) new_index[order[i]] = static_cast<std::uint32_t>(i);
  for (std::size_t i = 0; i < nn; ++i) nodes[i] = m.nodes[order[i]];
  m.nodes = std::move(nodes);
  for (auto& c : m.connectivity) c = new_index[c];

  const int npe = nodes_per_element(m.type);
  const std::size_t ne = m.elements();
  std::vector<std::uint64_t> element_key(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    Vec3 c{0, 0, 0};
    for (int a = 0; a < npe; ++a)
      for (int k = 0; k < 3; ++k) c[k] += m.nodes[m.node(e, a)][k] / npe;
    element_key[e] = key(c);
  }
  std::vector<std::uint32_t> eorder(ne);
  std::iota(eorder.begin(), eorder.end(), 0u);
  std::stable_sort(eorder.begin(), eorder.end(), [&](std::uint32_t a, std::uint32_t b) {
    return element_key[a] < element_key[b];
  });
  std::vector<std::uint32_t> conn(m.connectivity.size());
  for (std::size_t e = 0; e < ne; ++e)
    for (int a = 0; a < npe; ++a) conn[e * npe + a] = m.connectivity[eorder[e] * npe + a];
  m.connectivity = std::move(conn);
  m.faces.clear();
  m.adjacency.clear();
  return new_index;
}

void check_elements(const Mesh& m, std::string_view source) {
  const std::size_t ne = m.elements();
  if (ne == 0) throw InputError(fmt::format("{}: the solid mesh has no elements", source));
  double scale = 0.0;
  for (std::size_t e = 0; e < ne; ++e) scale = std::max(scale, std::abs(signed_measure(m, e)));
  for (std::size_t e = 0; e < ne; ++e) {
    const double v = signed_measure(m, e);
    if (!(v > 1e-12 * scale)) {
      const auto& x = m.nodes[m.node(e, 0)];
      throw InputError(fmt::format(
          "{}: element {} (first node at ({:.6g}, {:.6g}, {:.6g}) m) is {} "
          "(signed {} {:.3e}); elements must be positively oriented",
          source, e, x[0], x[1], x[2], std::abs(v) <= 1e-12 * scale ? "degenerate" : "inverted",
          m.type == ElementType::tet4 ? "volume" : "measure", v));
    }
  }
}

double face_area(const Mesh& m, const std::array<std::uint32_t, 3>& n) {
  switch (m.type) {
  case ElementType::bar2:
    return 1.0;
  case ElementType::tri3: {
    const auto& a = m.nodes[n[0]];
    const auto& b = m.nodes[n[1]];
    return 2.0 * std::numbers::pi * 0.5 * (a[1] + b[1]) * std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  case ElementType::tet4: {
    const auto c = cross(sub(m.nodes[n[1]], m.nodes[n[0]]), sub(m.nodes[n[2]], m.nodes[n[0]]));
    return 0.5 * std::sqrt(norm2(c));
  }
  }
  return 0.0;
}

} // namespace shockfrac::solid
