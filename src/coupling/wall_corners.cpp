// Corner cells: the faces grouped by fluid cell, their wall normals compared pairwise.
#include "coupling/wall_corners.hpp"

#include <algorithm>
#include <numeric>

namespace shockfrac::coupling {

void mark_corner_faces(std::span<const InterfaceCrossing> faces, std::vector<std::uint32_t>& order,
                       std::vector<std::uint8_t>& corner) {
  order.resize(faces.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return faces[a].fluid_cell < faces[b].fluid_cell;
  });
  corner.assign(faces.size(), 0);
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first + 1;
    while (last < order.size() && faces[order[last]].fluid_cell == faces[order[first]].fluid_cell)
      ++last;
    bool at_corner = false;
    for (std::size_t a = first; a < last && !at_corner; ++a)
      for (std::size_t b = a + 1; b < last && !at_corner; ++b) {
        const Vec3& na = faces[order[a]].hit.normal;
        const Vec3& nb = faces[order[b]].hit.normal;
        at_corner = na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2] < corner_normal_cosine;
      }
    for (std::size_t a = first; a < last; ++a) corner[order[a]] = at_corner ? 1 : 0;
    first = last;
  }
}

} // namespace shockfrac::coupling
