// The ghost layers that neighbouring boxes fill in a distributed run (design.md 6). The fluid
// starts the exchange where it fills the physical boundaries (every Runge-Kutta stage), fills
// those meanwhile and then finishes it; run/ implements it with par's non-blocking messages.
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
  /// axes). start: the layers sent are copied and the messages posted; finish: they are waited
  /// for and the ghosts written. Between the two, the caller may do work that neither reads the
  /// shared sides' ghosts nor needs them final.
  virtual void start(const Grid& grid, const Fields& w) = 0;
  virtual void finish(const Grid& grid, Fields& w) = 0;
  void exchange(const Grid& grid, Fields& w) {
    start(grid, w);
    finish(grid, w);
  }
};

} // namespace shockfrac::fluid
