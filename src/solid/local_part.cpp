// make_local_part (local_part.hpp).
#include "solid/local_part.hpp"

#include <algorithm>
#include <map>

namespace shockfrac::solid {
namespace {

std::uint32_t local_index(const std::vector<std::uint32_t>& sorted, std::uint32_t global) {
  return std::uint32_t(std::lower_bound(sorted.begin(), sorted.end(), global) - sorted.begin());
}

bool holds(const std::vector<std::uint32_t>& sorted, std::uint32_t global) {
  return std::binary_search(sorted.begin(), sorted.end(), global);
}

} // namespace

PartIndex index_parts(const Mesh& g, const ElementPartition& p) {
  PartIndex index;
  const auto parts = std::size_t(p.parts);
  index.elements.resize(parts);
  index.nodes.resize(parts);
  index.sends.resize(parts);
  for (std::size_t e = 0; e < p.owner.size(); ++e)
    index.elements[std::size_t(p.owner[e])].push_back(std::uint32_t(e));
  const int npe = nodes_per_element(g.type);
  for (std::size_t q = 0; q < parts; ++q) {
    auto& elements = index.elements[q];
    elements.insert(elements.end(), p.ghosts[q].begin(), p.ghosts[q].end());
    std::sort(elements.begin(), elements.end());
    auto& nodes = index.nodes[q];
    for (const auto e : elements)
      for (int a = 0; a < npe; ++a) nodes.push_back(g.node(e, a));
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    // What the owners send q: its ghosts (its own elements are owned by q) and its nodes owned
    // elsewhere, in ascending global order.
    for (const auto e : elements)
      if (p.owner[e] != int(q)) index.sends[std::size_t(p.owner[e])][int(q)].elements.push_back(e);
    for (const auto n : nodes)
      if (p.node_owner[n] != int(q))
        index.sends[std::size_t(p.node_owner[n])][int(q)].nodes.push_back(n);
  }
  return index;
}

LocalPart make_local_part(const Mesh& g, const ElementPartition& p, int rank) {
  return make_local_part(g, p, rank, index_parts(g, p));
}

LocalPart make_local_part(const Mesh& g, const ElementPartition& p, int rank,
                          const PartIndex& index) {
  LocalPart part;
  part.rank = rank;
  part.element_global = index.elements[std::size_t(rank)];
  part.node_global = index.nodes[std::size_t(rank)];
  const int npe = nodes_per_element(g.type), nf = faces_per_element(g.type);
  Mesh& m = part.mesh;
  m.geometry = g.geometry;
  m.type = g.type;
  m.symmetry = g.symmetry;
  for (const auto n : part.node_global) m.nodes.push_back(g.nodes[n]);
  for (const auto e : part.element_global)
    for (int a = 0; a < npe; ++a)
      m.connectivity.push_back(local_index(part.node_global, g.node(e, a)));
  m.adjacency.resize(part.element_global.size() * nf);
  for (std::size_t le = 0; le < part.element_global.size(); ++le) {
    const auto e = part.element_global[le];
    for (int f = 0; f < nf; ++f) {
      const auto nb = g.adjacency[e * nf + f];
      if (nb >= 0 && holds(part.element_global, std::uint32_t(nb))) {
        m.adjacency[le * nf + f] =
            std::int32_t(local_index(part.element_global, std::uint32_t(nb)));
        continue;
      }
      BoundaryFace face;
      if (nb < 0) {
        face = g.faces[-1 - nb];
      } else { // a cut face
        face.nodes = element_face(g, e, f);
        face.tag = FaceTag::axis;
      }
      for (int a = 0; a < nodes_per_face(g.type); ++a)
        face.nodes[a] = local_index(part.node_global, face.nodes[a]);
      face.element = std::uint32_t(le);
      face.local = std::uint8_t(f);
      m.adjacency[le * nf + f] = -1 - std::int32_t(m.faces.size());
      m.faces.push_back(face);
    }
  }
  for (const auto e : part.element_global) part.owned_element.push_back(p.owner[e] == rank);
  for (const auto n : part.node_global) part.owned_node.push_back(p.node_owner[n] == rank);

  // Links: what each other rank q holds of ours (index.sends), and what we hold of q's.
  std::map<int, LocalPart::Link> links;
  for (const auto& [q, sent] : index.sends[std::size_t(rank)]) {
    auto& link = links[q];
    for (const auto e : sent.elements)
      link.send_elements.push_back(local_index(part.element_global, e));
    for (const auto n : sent.nodes) link.send_nodes.push_back(local_index(part.node_global, n));
  }
  for (std::size_t le = 0; le < part.element_global.size(); ++le)
    if (const int q = p.owner[part.element_global[le]]; q != rank)
      links[q].receive_elements.push_back(std::uint32_t(le));
  for (std::size_t ln = 0; ln < part.node_global.size(); ++ln)
    if (const int q = p.node_owner[part.node_global[ln]]; q != rank)
      links[q].receive_nodes.push_back(std::uint32_t(ln));
  for (auto& [q, link] : links) { // ascending rank
    link.rank = q;
    part.links.push_back(std::move(link));
  }
  return part;
}

} // namespace shockfrac::solid
