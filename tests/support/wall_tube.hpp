// A 1D water tube of `cells` cells in front of a wall at x = 0 that sits `offset` of a cell past
// the last face before it (10 more cells behind it for the body), at rest: the grid of the
// embedded-wall order tests.
#pragma once

#include "fluid/fluid_options.hpp"

namespace shockfrac::test {

inline fluid::FluidOptions wall_tube(double fluid_length, int cells, double offset,
                                     fluid::Limiter limiter) {
  const double h = fluid_length / cells;
  fluid::FluidOptions fo;
  fo.geometry = Geometry::one_d;
  fo.grid.min = {-(cells + offset) * h};
  fo.grid.max = {fo.grid.min[0] + (cells + 10) * h};
  fo.grid.h = h;
  fo.initial.type = fluid::InitialType::ambient;
  fo.scheme.limiter = limiter;
  return fo;
}

} // namespace shockfrac::test
