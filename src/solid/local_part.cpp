// make_local_part (local_part.hpp).
#include "solid/local_part.hpp"

#include <algorithm>

namespace shockfrac::solid {
namespace {

// Ascending elements of part q (owned and ghosts) and their ascending nodes.
void part_sets(const Mesh& m, const ElementPartition& p, int q,
               std::vector<std::uint32_t>& elements, std::vector<std::uint32_t>& nodes) {
  elements.clear();
  for (std::size_t e = 0; e < p.owner.size(); ++e)
    if (p.owner[e] == q) elements.push_back(std::uint32_t(e));
  elements.insert(elements.end(), p.ghosts[q].begin(), p.ghosts[q].end());
  std::sort(elements.begin(), elements.end());
  nodes.clear();
  const int npe = nodes_per_element(m.type);
  for (const auto e : elements)
    for (int a = 0; a < npe; ++a) nodes.push_back(m.node(e, a));
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
}

std::uint32_t local_index(const std::vector<std::uint32_t>& sorted, std::uint32_t global) {
  return std::uint32_t(std::lower_bound(sorted.begin(), sorted.end(), global) - sorted.begin());
}

bool holds(const std::vector<std::uint32_t>& sorted, std::uint32_t global) {
  return std::binary_search(sorted.begin(), sorted.end(), global);
}

} // namespace

LocalPart make_local_part(const Mesh& g, const ElementPartition& p, int rank) {
  LocalPart part;
  part.rank = rank;
  part_sets(g, p, rank, part.element_global, part.node_global);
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

  // Links: what each other rank q holds of ours, and what we hold of q's.
  std::vector<std::uint32_t> q_elements, q_nodes;
  for (int q = 0; q < p.parts; ++q) {
    if (q == rank) continue;
    LocalPart::Link link;
    link.rank = q;
    part_sets(g, p, q, q_elements, q_nodes);
    for (const auto e : q_elements)
      if (p.owner[e] == rank) link.send_elements.push_back(local_index(part.element_global, e));
    for (const auto n : q_nodes)
      if (p.node_owner[n] == rank) link.send_nodes.push_back(local_index(part.node_global, n));
    for (std::size_t le = 0; le < part.element_global.size(); ++le)
      if (p.owner[part.element_global[le]] == q) link.receive_elements.push_back(std::uint32_t(le));
    for (std::size_t ln = 0; ln < part.node_global.size(); ++ln)
      if (p.node_owner[part.node_global[ln]] == q) link.receive_nodes.push_back(std::uint32_t(ln));
    if (!link.send_nodes.empty() || !link.receive_nodes.empty() || !link.send_elements.empty() ||
        !link.receive_elements.empty())
      part.links.push_back(std::move(link));
  }
  return part;
}

} // namespace shockfrac::solid
