// Numerical fluxes for the stiffened gas in the face-normal frame (physics.md 3.1): HLLC with
// Einfeldt/Davis wave speeds (inline, vectorizable), exact Godunov and Roe. One 1D solver serves
// every direction: callers rotate the velocity so that `u` is the normal component.
#pragma once

#include "fluid/fluid_options.hpp"
#include "fluid/simd.hpp"
#include "fluid/stiffened_gas.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::fluid {

/// A face-frame state or flux of one face (T = double) or of simd::lanes faces (T = simd::vd):
/// density, normal velocity, two tangential velocities, pressure; or the five flux components.
template <class T>
struct FaceState {
  T rho, u, v, w, p;
};
template <class T>
struct FaceFlux {
  T rho, mn, mt1, mt2, E;
};

/// HLLC flux (per area and time) between face-frame states l and r (u normal to the face).
/// Davis wave speeds S_L = min(u_l - c_l, u_r - c_r), S_R = max(u_l + c_l, u_r + c_r) with the
/// stiffened-gas sound speeds: they bound the Roe (Einfeldt) speeds for the weak waves of this
/// problem and need two square roots instead of five.
template <class T>
inline FaceFlux<T> hllc(const FaceState<T>& l, const FaceState<T>& r, double g, double pinf) {
  using namespace simd;
  const T zero{};
  const T cl = sqrt_ratio_(g * (l.p + pinf), l.rho), cr = sqrt_ratio_(g * (r.p + pinf), r.rho);
  const T s_l = min_(l.u - cl, r.u - cr);
  const T s_r = max_(l.u + cl, r.u + cr);
  const T ml = l.rho * (s_l - l.u), mr = r.rho * (s_r - r.u);
  // S* = num / den with den = ml - mr < 0 (ml <= -rho_l c_l, mr >= rho_r c_r).
  const T num = r.p - l.p + l.u * ml - r.u * mr, den = ml - mr;
  // Upwind side of the contact (S* >= 0); coefficient min(S_L, 0) or max(S_R, 0) selects F_K
  // or F*_K. Only that side's state and energy enter the flux.
  const auto left = num <= 0.0;
  const T rho = select_(left, l.rho, r.rho), u = select_(left, l.u, r.u);
  const T v = select_(left, l.v, r.v), w = select_(left, l.w, r.w), p = select_(left, l.p, r.p);
  const T sk = select_(left, s_l, s_r);
  const T coef = select_(left, min_(s_l, zero), max_(s_r, zero));
  const T e = (p + g * pinf) * (1.0 / (g - 1.0)) + 0.5 * rho * (u * u + v * v + w * w);
  // U*_K - U_K written with delta = (S* - u)/(S_K - S*) = t den and delta S* = t num, where
  // t = (num - u den) / (den (S_K den - num)): one division, and exactly zero when S* = u, so
  // that a uniform state keeps exactly its physical flux (free-stream preservation).
  const T t = (num - u * den) / (den * (sk * den - num));
  const T drho = rho * t * den;
  const T mu = rho * u;
  const T de = t * (den * (e + p) + rho * (sk - u) * num);
  return {mu + coef * drho, mu * u + p + coef * sk * drho, mu * v + coef * drho * v,
          mu * w + coef * drho * w, (e + p) * u + coef * de};
}

inline Conserved hllc_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos) {
  const FaceFlux<double> f =
      hllc<double>({l.rho, l.u, l.v, l.w, l.p}, {r.rho, r.u, r.v, r.w, r.p}, eos.gamma, eos.p_inf);
  return {f.rho, f.mn, f.mt1, f.mt2, f.E};
}

/// Godunov flux from the exact Riemann solution sampled at x/t = 0.
Conserved exact_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos);

/// Roe flux with Harten's entropy fix (same-gamma stiffened gas).
Conserved roe_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos);

/// The flux named by `scheme`.
inline Conserved numerical_flux(FluxScheme scheme, const Primitive& l, const Primitive& r,
                                const StiffenedGas& eos) {
  switch (scheme) {
  case FluxScheme::hllc:
    return hllc_flux(l, r, eos);
  case FluxScheme::exact:
    return exact_flux(l, r, eos);
  case FluxScheme::roe:
    return roe_flux(l, r, eos);
  }
  return hllc_flux(l, r, eos);
}

} // namespace shockfrac::fluid
