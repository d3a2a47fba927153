// Owner-computes assembly of the nodal internal force (physics.md 3.4) over threads: elements in
// one contiguous range per thread; a node touched by one range only is summed by that thread in
// place, a node touched by several (shared) gets its contributions after the element pass from
// a per-element slot, in ascending element order. Either way each node's sum runs in element
// order: the force is the serial one, bitwise, whatever the thread count. The ranges start at
// multiples of `block` elements, the unit of the element pass's ordered sums (energies, peaks).
#pragma once

#include "solid/mesh.hpp"

#include <cstdint>
#include <vector>

namespace shockfrac::solid {

struct ForceAssembly {
  static constexpr std::size_t block = 512; // elements per ordered partial sum
  int threads = 1;
  std::vector<std::size_t> range;        // threads + 1 element bounds
  std::vector<std::uint8_t> shared;      // per node: 1 when several ranges touch it
  std::vector<std::int32_t> slot;        // per element: its deferred slot; -1 if no shared node
  std::vector<std::uint32_t> shared_ids; // the shared nodes
  // Per shared node i: entries first[i]..first[i+1] of (slot * npe + a), ascending element.
  std::vector<std::uint32_t> first, entries;
  std::vector<double> deferred; // nc values per (slot, a)
};

/// The plan for `threads` ranges of the mesh's elements, each a whole number of blocks.
ForceAssembly plan_force_assembly(const Mesh& mesh, int threads);

/// Adds the deferred contributions into f (nc per node) for the shared nodes of this thread's
/// share (thread t of nt, inside a parallel region; t = 0, nt = 1 outside one).
void add_deferred_forces(const ForceAssembly& plan, int nc, double* f, int t, int nt);

} // namespace shockfrac::solid
