// The solid's elements split over ranks (design.md 6): each element has one owner; each node the
// owner of its lowest element; each part the ghost elements its owned elements need (those that
// share a node with one, and those within the nonlocal radius, physics.md 6.1).
#pragma once

#include "solid/mesh.hpp"

#include <cstdint>
#include <vector>

namespace shockfrac::solid {

/// metis: k-way on the face dual graph (fixed seed); bisection: recursive coordinate bisection
/// of the centroids (the fallback of a build without METIS).
enum class PartitionMethod : std::uint8_t { metis, bisection };

/// Whether this build has METIS (CMake: found libmetis).
bool metis_available();
/// metis when available, else bisection.
PartitionMethod default_partition_method();

struct ElementPartition {
  int parts = 1;
  PartitionMethod method = PartitionMethod::bisection;
  std::vector<std::int32_t> owner;                // per element
  std::vector<std::int32_t> node_owner;           // per node: the owner of its lowest element
  std::vector<std::vector<std::uint32_t>> ghosts; // per part, ascending element ids
};

/// Owner of each element; deterministic. InputError for parts < 1 or more parts than elements.
std::vector<std::int32_t> partition_elements(const Mesh& mesh, int parts, PartitionMethod method);

/// The partition with node owners and ghost sets. ghost_radius > 0 (nonlocal damage): elements
/// whose centroid lies within it of an owned element's are ghosts too, and so is, per symmetry
/// plane the mesh has faces on, its lowest element on that plane (so that every part's nonlocal
/// average mirrors across the same planes).
ElementPartition make_partition(const Mesh& mesh, int parts, PartitionMethod method,
                                double ghost_radius);

} // namespace shockfrac::solid
