// Structure-of-arrays storage of five cell fields (conserved rho, mx, my, mz, E or primitive
// rho, u, v, w, p) over a grid's storage cells (interior and ghosts), x fastest.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace shockfrac::fluid {

using Fields = std::array<std::vector<double>, 5>;

inline Fields make_fields(std::size_t cells, double value = 0.0) {
  Fields f;
  for (auto& v : f) v.assign(cells, value);
  return f;
}

} // namespace shockfrac::fluid
