// Recursive coordinate bisection of element centroids (partition.hpp's fallback without METIS).
#pragma once

#include "core/vec3.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::solid {

/// Part of each point: the set cut across its longest extent, in proportion to the parts on each
/// side (ties broken by index), recursively. Deterministic.
std::vector<std::int32_t> bisect_points(std::span<const Vec3> points, int parts);

} // namespace shockfrac::solid
