// Element partition, node owners and ghost sets (partition.hpp).
#include "solid/partition.hpp"

#include "core/error.hpp"
#include "solid/partition_bisection.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#if SHOCKFRAC_METIS
#include <metis.h>
#endif

namespace shockfrac::solid {
namespace {

Vec3 element_centroid(const Mesh& m, std::size_t e) {
  const int npe = nodes_per_element(m.type);
  Vec3 c{0, 0, 0};
  for (int a = 0; a < npe; ++a)
    for (int k = 0; k < 3; ++k) c[k] += m.nodes[m.node(e, a)][k] / npe;
  return c;
}

#if SHOCKFRAC_METIS
// METIS k-way on the dual graph whose edges are the shared faces; seed and options fixed.
std::vector<std::int32_t> metis_parts(const Mesh& m, int parts) {
  const std::size_t ne = m.elements();
  const int nf = faces_per_element(m.type);
  std::vector<idx_t> xadj(ne + 1, 0), adjncy;
  for (std::size_t e = 0; e < ne; ++e) {
    for (int f = 0; f < nf; ++f)
      if (const auto nb = m.adjacency[e * nf + f]; nb >= 0) adjncy.push_back(nb);
    xadj[e + 1] = static_cast<idx_t>(adjncy.size());
  }
  idx_t nvtxs = static_cast<idx_t>(ne), ncon = 1, nparts = parts, objval = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  options[METIS_OPTION_NUMBERING] = 0;
  std::vector<idx_t> part(ne, 0);
  const int status =
      METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr,
                          &nparts, nullptr, nullptr, options, &objval, part.data());
  if (status != METIS_OK)
    throw NumericalError(fmt::format("solid partition: METIS_PartGraphKway failed ({}) for {} "
                                     "elements in {} parts",
                                     status, ne, parts));
  return {part.begin(), part.end()};
}
#endif

// Per node, the elements holding it (CSR).
struct Incidence {
  std::vector<std::uint32_t> first, elements;
};

Incidence node_incidence(const Mesh& m) {
  const std::size_t ne = m.elements(), nn = m.nodes.size();
  const int npe = nodes_per_element(m.type);
  Incidence inc;
  inc.first.assign(nn + 1, 0);
  for (std::size_t e = 0; e < ne; ++e)
    for (int a = 0; a < npe; ++a) ++inc.first[m.node(e, a) + 1];
  for (std::size_t n = 0; n < nn; ++n) inc.first[n + 1] += inc.first[n];
  inc.elements.resize(inc.first.back());
  std::vector<std::uint32_t> fill(inc.first.begin(), inc.first.end() - 1);
  for (std::size_t e = 0; e < ne; ++e)
    for (int a = 0; a < npe; ++a) inc.elements[fill[m.node(e, a)]++] = std::uint32_t(e);
  return inc;
}

// Elements within `radius` (centroids) of an element of another part become its ghosts.
void add_radius_ghosts(const Mesh& m, const std::vector<std::int32_t>& owner, double radius,
                       std::vector<std::vector<std::uint32_t>>& ghosts) {
  const std::size_t ne = m.elements();
  std::vector<Vec3> c(ne);
  for (std::size_t e = 0; e < ne; ++e) c[e] = element_centroid(m, e);
  Vec3 lo = c[0];
  for (const auto& x : c)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]);
  const auto cell = [&](const Vec3& x) {
    std::array<long, 3> i{};
    for (int k = 0; k < 3; ++k) i[k] = static_cast<long>(std::floor((x[k] - lo[k]) / radius));
    return i;
  };
  std::map<std::array<long, 3>, std::vector<std::uint32_t>> bins;
  for (std::size_t e = 0; e < ne; ++e) bins[cell(c[e])].push_back(std::uint32_t(e));
  const double r2 = radius * radius;
  for (std::size_t e = 0; e < ne; ++e) {
    const auto i = cell(c[e]);
    for (long d0 = -1; d0 <= 1; ++d0)
      for (long d1 = -1; d1 <= 1; ++d1)
        for (long d2 = -1; d2 <= 1; ++d2) {
          const auto it = bins.find({i[0] + d0, i[1] + d1, i[2] + d2});
          if (it == bins.end()) continue;
          for (const auto g : it->second) {
            if (owner[g] == owner[e]) continue;
            double s = 0.0;
            for (int k = 0; k < 3; ++k) s += (c[e][k] - c[g][k]) * (c[e][k] - c[g][k]);
            if (s <= r2) ghosts[owner[e]].push_back(g);
          }
        }
  }
}

} // namespace

bool metis_available() {
  return SHOCKFRAC_METIS != 0;
}

PartitionMethod default_partition_method() {
  return metis_available() ? PartitionMethod::metis : PartitionMethod::bisection;
}

std::vector<std::int32_t> partition_elements(const Mesh& mesh, int parts, PartitionMethod method) {
  const std::size_t ne = mesh.elements();
  if (parts < 1 || static_cast<std::size_t>(parts) > ne)
    throw InputError(fmt::format("solid partition: {} parts for a mesh of {} elements; expected "
                                 "1 to {} (use fewer ranks)",
                                 parts, ne, ne));
  std::vector<std::int32_t> owner(ne, 0);
  if (parts == 1) return owner;
  if (method == PartitionMethod::metis) {
#if SHOCKFRAC_METIS
    owner = metis_parts(mesh, parts);
#else
    throw InputError("solid partition: this build has no METIS; use bisection");
#endif
  } else {
    std::vector<Vec3> c(ne);
    for (std::size_t e = 0; e < ne; ++e) c[e] = element_centroid(mesh, e);
    owner = bisect_points(c, parts);
  }
  std::vector<std::size_t> count(parts, 0);
  for (const auto p : owner) ++count[p];
  for (int p = 0; p < parts; ++p)
    if (count[p] == 0)
      throw InputError(fmt::format("solid partition: part {} of {} is empty ({} elements); use "
                                   "fewer ranks",
                                   p, parts, ne));
  return owner;
}

ElementPartition make_partition(const Mesh& mesh, int parts, PartitionMethod method,
                                double ghost_radius) {
  ElementPartition p;
  p.parts = parts;
  p.method = method;
  p.owner = partition_elements(mesh, parts, method);
  const std::size_t ne = mesh.elements();
  const int npe = nodes_per_element(mesh.type);
  p.node_owner.assign(mesh.nodes.size(), -1);
  for (std::size_t e = 0; e < ne; ++e)
    for (int a = 0; a < npe; ++a)
      if (auto& o = p.node_owner[mesh.node(e, a)]; o < 0) o = p.owner[e];
  p.ghosts.assign(parts, {});
  if (parts == 1) return p;
  // Every element holding a node of an owned element: the node's force and mass are complete.
  const Incidence inc = node_incidence(mesh);
  for (std::size_t e = 0; e < ne; ++e)
    for (int a = 0; a < npe; ++a) {
      const auto n = mesh.node(e, a);
      for (auto k = inc.first[n]; k < inc.first[n + 1]; ++k)
        if (const auto g = inc.elements[k]; p.owner[g] != p.owner[e])
          p.ghosts[p.owner[e]].push_back(g);
    }
  if (ghost_radius > 0.0) {
    add_radius_ghosts(mesh, p.owner, ghost_radius * (1.0 + 1e-6), p.ghosts);
    for (const FaceTag plane : {FaceTag::symmetry_y, FaceTag::symmetry_z}) {
      std::uint32_t carrier = std::uint32_t(-1);
      for (const auto& f : mesh.faces)
        if (f.tag == plane) carrier = std::min(carrier, f.element);
      if (carrier == std::uint32_t(-1)) continue;
      for (int q = 0; q < parts; ++q)
        if (q != p.owner[carrier]) p.ghosts[q].push_back(carrier);
    }
  }
  for (auto& g : p.ghosts) {
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
  }
  return p;
}

} // namespace shockfrac::solid
