// The one small vector of shockfrac: a point, direction or velocity in (x, y, z) or (x, r, 0).
#pragma once

#include <array>

namespace shockfrac {

using Vec3 = std::array<double, 3>;

} // namespace shockfrac
