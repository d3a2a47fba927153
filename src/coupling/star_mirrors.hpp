// The interface stars' mirror images across the 3D domain's symmetry planes (physics.md 3.3): a
// Gauss point near a plane averages the stars of both sides, as it does in the mirrored domain.
#pragma once

#include "core/geometry.hpp"
#include "coupling/load_transfer.hpp"

#include <vector>

namespace shockfrac::coupling {

/// Appends the image across y = 0 (planes.y) and z = 0 (planes.z), and across both, of every
/// star within `reach` (m, the load search's largest radius) of the plane or planes.
void add_mirror_images(std::vector<InterfaceStar>& stars, SymmetryPlanes planes, double reach);

} // namespace shockfrac::coupling
