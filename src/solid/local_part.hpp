// One rank's piece of a partitioned solid mesh (partition.hpp): its owned and ghost elements and
// their nodes, numbered in ascending global order (so that every sum over a node's elements or a
// list's neighbours runs in the serial order), and what it exchanges with each other rank.
#pragma once

#include "solid/partition.hpp"

#include <cstdint>
#include <map>
#include <vector>

namespace shockfrac::solid {

struct LocalPart {
  int rank = 0;
  Mesh mesh; // boundary faces tagged as in the global mesh; cut faces (a ghost's face toward an
             // element the part lacks) tagged axis: neither loaded nor seeding the exterior
  std::vector<std::uint32_t> element_global, node_global; // ascending
  std::vector<std::uint8_t> owned_element;                // per local element
  std::vector<std::uint8_t> owned_node;                   // per local node: its owner is rank
  /// With one other rank, local indices in ascending global order: the owned nodes and elements
  /// it holds as halo nodes and ghosts (sent), and ours that it owns (received).
  struct Link {
    int rank = 0;
    std::vector<std::uint32_t> send_nodes, receive_nodes, send_elements, receive_elements;
  };
  std::vector<Link> links; // ascending rank
};

/// Every part's elements (owned and ghosts) and nodes, ascending, and what each part's owners
/// send it (global ids, ascending): found in one pass over the parts, O(N log N) in all, so that
/// rank 0 makes every piece without an O(P N) search per piece.
struct PartIndex {
  struct Sent {
    std::vector<std::uint32_t> elements, nodes;
  };
  std::vector<std::vector<std::uint32_t>> elements, nodes; // per part
  std::vector<std::map<int, Sent>> sends;                  // per owning part: per receiving part
};
PartIndex index_parts(const Mesh& global, const ElementPartition& p);

/// Rank `rank`'s piece of `global` under `p` (from the index of every part, or a fresh one).
LocalPart make_local_part(const Mesh& global, const ElementPartition& p, int rank,
                          const PartIndex& index);
LocalPart make_local_part(const Mesh& global, const ElementPartition& p, int rank);

} // namespace shockfrac::solid
