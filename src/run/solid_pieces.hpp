// The snapshots of a partitioned solid (design.md 6): a .vtu piece per rank and the .pvtu that
// joins them, written without gathering the body.
#pragma once

#include "run/distributed_solid.hpp"
#include "run/physics_model.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shockfrac::run {

/// Every rank writes its owned elements (and the nodes they use) as fields/solid_NNNN_rR.vtu,
/// rank 0 the solid_NNNN.pvtu that the .pvd lists (collective). `only`: output.fields.
WrittenField write_solid_pieces(const DistributedSolid& solid, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only);

} // namespace shockfrac::run
