// Reconstruction of primitive variables (physics.md 3.1) as pointwise, branch-free functions:
// MUSCL limited slopes (none = first order, minmod, van Leer, MC, superbee) and the MP5 face value.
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
    // 2 a b / (a + b) where a b > 0, else 0 (the quotient of the other lanes is discarded).
    const T prod = back * fwd;
    return select_(prod > 0.0, (2.0 * prod) / (back + fwd), zero);
  } else if constexpr (L == Limiter::superbee) {
    const T a = abs_(back), b = abs_(fwd);
    const T m = max_(min_(2.0 * a, b), min_(a, 2.0 * b));
    return select_(back * fwd > 0.0, select_(back > 0.0, m, -m), zero);
  } else {
    const T m = min_(2.0 * min_(abs_(back), abs_(fwd)), 0.5 * abs_(back + fwd));
    return select_(back * fwd > 0.0, select_(back > 0.0, m, -m), zero);
  }
}

template <class T>
inline T minmod_(T a, T b) {
  using namespace simd;
  return select_(a * b > 0.0, select_(a > 0.0, min_(a, b), max_(a, b)), T{});
}

/// Face value at i + 1/2 of cell i from u_{i-2} .. u_{i+2}: the fifth-order interpolant held
/// inside the monotonicity-preserving bounds of Suresh and Huynh (1997), alpha = 4 (their
/// early acceptance with epsilon = 0: the fields carry units, so no absolute tolerance).
template <class T>
inline T mp5_face(T um2, T um1, T u0, T up1, T up2) {
  using namespace simd;
  const T ul = (2.0 * um2 - 13.0 * um1 + 47.0 * u0 + 27.0 * up1 - 3.0 * up2) * (1.0 / 60.0);
  // Between u0 and the monotonicity-preserving value u0 + minmod(du+, 4 du-): no limiting. Most
  // faces of a smooth or quiescent flow end here (all lanes at once).
  const T ump = u0 + minmod_(up1 - u0, 4.0 * (u0 - um1));
  const auto plain = (ul - u0) * (ul - ump) <= 0.0;
  if (all_(plain)) return ul;
  const T dm = um2 - 2.0 * um1 + u0, d0 = um1 - 2.0 * u0 + up1, dp = u0 - 2.0 * up1 + up2;
  const T m4p = minmod_(minmod_(4.0 * d0 - dp, 4.0 * dp - d0), minmod_(d0, dp));
  const T m4m = minmod_(minmod_(4.0 * d0 - dm, 4.0 * dm - d0), minmod_(d0, dm));
  const T uul = u0 + 4.0 * (u0 - um1);
  const T umd = 0.5 * (u0 + up1) - 0.5 * m4p;
  const T ulc = u0 + 0.5 * (u0 - um1) + (4.0 / 3.0) * m4m;
  const T lo = max_(min_(min_(u0, up1), umd), min_(min_(u0, uul), ulc));
  const T hi = min_(max_(max_(u0, up1), umd), max_(max_(u0, uul), ulc));
  return select_(plain, ul, ul + minmod_(lo - ul, hi - ul));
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
  case Limiter::superbee:
    return limited_slope<Limiter::superbee, double>(back, fwd);
  case Limiter::mp5: // not a slope limiter (see mp5_face)
    break;
  }
  return 0.0;
}

} // namespace shockfrac::fluid
