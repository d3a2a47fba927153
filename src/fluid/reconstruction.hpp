// MUSCL reconstruction of primitive variables (physics.md 3.1): limited slopes (none = first
// order, minmod, van Leer, MC) as pointwise, branch-free functions.
#pragma once

#include "fluid/fluid_options.hpp"
#include "fluid/simd.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::fluid {

/// Limited slope of a cell from its backward and forward differences (same units as the data).
/// T is double or a simd::vd of several cells.
template <Limiter L, class T>
inline T limited_slope(T back, T fwd) {
  using namespace simd;
  const T zero{};
  if constexpr (L == Limiter::none) {
    return zero * (back + fwd);
  } else if constexpr (L == Limiter::minmod) {
    const T m = min_(abs_(back), abs_(fwd));
    return select_(back * fwd > 0.0, select_(back > 0.0, m, -m), zero);
  } else if constexpr (L == Limiter::van_leer) {
    // 2 a b / (a + b) where a b > 0, else 0; written without a division under a branch.
    const T prod = max_(back * fwd, zero);
    const T m = 2.0 * prod / (abs_(back) + abs_(fwd) + 1e-300);
    return select_(back > 0.0, m, -m);
  } else {
    const T m = min_(2.0 * min_(abs_(back), abs_(fwd)), 0.5 * abs_(back + fwd));
    return select_(back * fwd > 0.0, select_(back > 0.0, m, -m), zero);
  }
}

inline double limited_slope(Limiter l, double back, double fwd) {
  switch (l) {
  case Limiter::none:
    return limited_slope<Limiter::none, double>(back, fwd);
  case Limiter::minmod:
    return limited_slope<Limiter::minmod, double>(back, fwd);
  case Limiter::van_leer:
    return limited_slope<Limiter::van_leer, double>(back, fwd);
  case Limiter::mc:
    return limited_slope<Limiter::mc, double>(back, fwd);
  }
  return 0.0;
}

} // namespace shockfrac::fluid
