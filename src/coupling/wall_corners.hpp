// Corner cells of the embedded boundary (docs/model.md 7.2.2, "Corners"): fluid cells whose
// crossed faces meet walls of different orientation, as at a concave edge or corner of the body
// or a crack's tip. There the faces' staircase does not add up to the walls it stands for, and
// the star's tangential velocity carried through the faces is a source of mass.
#pragma once

#include "coupling/intersector.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::coupling {

/// A cell is a corner when the wall normals at two of its crossed faces make more than 45
/// degrees: their dot product below this.
inline constexpr double corner_normal_cosine = 0.70710678118654752;

/// For each face of `faces`: 1 when its fluid cell is a corner, else 0. `order` is scratch
/// space (the faces by fluid cell), kept to save allocations.
void mark_corner_faces(std::span<const InterfaceCrossing> faces, std::vector<std::uint32_t>& order,
                       std::vector<std::uint8_t>& corner);

} // namespace shockfrac::coupling
