// add_mirror_images: the stars near y = 0 and z = 0 reflected, point and normal.
#include "coupling/star_mirrors.hpp"

namespace shockfrac::coupling {

namespace {
InterfaceStar reflected(InterfaceStar s, bool y, bool z) {
  if (y) s.point[1] = -s.point[1], s.normal[1] = -s.normal[1];
  if (z) s.point[2] = -s.point[2], s.normal[2] = -s.normal[2];
  return s;
}
} // namespace

void add_mirror_images(std::vector<InterfaceStar>& stars, SymmetryPlanes planes, double reach) {
  const std::size_t n = stars.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool y = planes.y && stars[i].point[1] < reach;
    const bool z = planes.z && stars[i].point[2] < reach;
    if (y) stars.push_back(reflected(stars[i], true, false));
    if (z) stars.push_back(reflected(stars[i], false, true));
    if (y && z) stars.push_back(reflected(stars[i], true, true));
  }
}

} // namespace shockfrac::coupling
