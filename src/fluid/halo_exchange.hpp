// The ghost layers that neighbouring boxes fill in a distributed run (design.md 6). The fluid
// calls the exchange where it fills the physical boundaries (every Runge-Kutta stage); run/
// implements it with par's messages.
#pragma once

#include "fluid/fields.hpp"
#include "fluid/grid.hpp"

#include <array>

namespace shockfrac::fluid {

/// Per side (x-, x+, y-, y+, z-, z+): whether a neighbouring box lies there (no boundary).
using SharedSides = std::array<bool, 6>;

class HaloExchange {
public:
  virtual ~HaloExchange() = default;
  virtual SharedSides shared_sides() const = 0;
  /// Fills the ghost layers of the primitive fields `w` on the shared sides with the
  /// neighbours' interior cells (the layers next to the cut, over the interior of the other
  /// axes).
  virtual void exchange(const Grid& grid, Fields& w) = 0;
};

} // namespace shockfrac::fluid
