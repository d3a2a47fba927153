// MUSCL reconstruction of primitive variables (physics.md 3.1): limited slopes (none = first
// order, minmod, van Leer, MC) as pointwise, branch-free functions.
#pragma once

#include "fluid/fluid_options.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::fluid {

/// Limited slope of a cell from its backward and forward differences (same units as the data).
template <Limiter L>
inline double limited_slope(double back, double fwd) {
  if constexpr (L == Limiter::none) {
    return 0.0 * (back + fwd);
  } else if constexpr (L == Limiter::minmod) {
    const double m = std::min(std::abs(back), std::abs(fwd));
    return back * fwd > 0.0 ? std::copysign(m, back) : 0.0;
  } else if constexpr (L == Limiter::van_leer) {
    const double prod = back * fwd;
    return prod > 0.0 ? 2.0 * prod / (back + fwd) : 0.0;
  } else {
    const double m = std::min(2.0 * std::min(std::abs(back), std::abs(fwd)),
                              0.5 * std::abs(back + fwd));
    return back * fwd > 0.0 ? std::copysign(m, back) : 0.0;
  }
}

inline double limited_slope(Limiter l, double back, double fwd) {
  switch (l) {
  case Limiter::none: return limited_slope<Limiter::none>(back, fwd);
  case Limiter::minmod: return limited_slope<Limiter::minmod>(back, fwd);
  case Limiter::van_leer: return limited_slope<Limiter::van_leer>(back, fwd);
  case Limiter::mc: return limited_slope<Limiter::mc>(back, fwd);
  }
  return 0.0;
}

} // namespace shockfrac::fluid
