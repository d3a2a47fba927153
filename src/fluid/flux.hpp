// Numerical fluxes for the stiffened gas in the face-normal frame (physics.md 3.1): HLLC with
// Einfeldt/Davis wave speeds (inline, vectorizable), exact Godunov and Roe. One 1D solver serves
// every direction: callers rotate the velocity so that `u` is the normal component.
#pragma once

#include "fluid/fluid_options.hpp"
#include "fluid/stiffened_gas.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::fluid {

/// HLLC flux (per area and time) between face-frame states l and r (u normal to the face).
/// Wave speeds: S_L = min(u_l - c_l, u~ - c~), S_R = max(u_r + c_r, u~ + c~) with Roe averages;
/// c~^2 = (gamma - 1)(H~ - |V~|^2 / 2) holds for the stiffened gas as for the ideal gas.
inline Conserved hllc_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos) {
  const double g = eos.gamma, pinf = eos.p_inf, gm1 = g - 1.0;
  const double cl = std::sqrt(g * (l.p + pinf) / l.rho);
  const double cr = std::sqrt(g * (r.p + pinf) / r.rho);
  const double kl = 0.5 * (l.u * l.u + l.v * l.v + l.w * l.w);
  const double kr = 0.5 * (r.u * r.u + r.v * r.v + r.w * r.w);
  const double el = (l.p + g * pinf) / gm1 + l.rho * kl;
  const double er = (r.p + g * pinf) / gm1 + r.rho * kr;
  const double sl_rho = std::sqrt(l.rho), sr_rho = std::sqrt(r.rho);
  const double wl = sl_rho / (sl_rho + sr_rho), wr = 1.0 - wl;
  const double ut = wl * l.u + wr * r.u, vt = wl * l.v + wr * r.v, wt = wl * l.w + wr * r.w;
  const double ht = wl * (el + l.p) / l.rho + wr * (er + r.p) / r.rho;
  const double ct = std::sqrt(std::max(gm1 * (ht - 0.5 * (ut * ut + vt * vt + wt * wt)), 0.0));
  const double s_l = std::min(l.u - cl, ut - ct);
  const double s_r = std::max(r.u + cr, ut + ct);
  const double ml = l.rho * (s_l - l.u), mr = r.rho * (s_r - r.u);
  const double s_star = (r.p - l.p + l.u * ml - r.u * mr) / (ml - mr);
  // Upwind side of the contact; coefficient min(S_L, 0) or max(S_R, 0) selects F_K or F*_K.
  const bool left = s_star >= 0.0;
  const double rho = left ? l.rho : r.rho, u = left ? l.u : r.u, v = left ? l.v : r.v;
  const double w = left ? l.w : r.w, p = left ? l.p : r.p, e = left ? el : er;
  const double sk = left ? s_l : s_r;
  const double coef = left ? std::min(s_l, 0.0) : std::max(s_r, 0.0);
  const double m = rho * (sk - u);
  const double f = m / (sk - s_star);  // rho* of the star state
  const double mu = rho * u;
  const Conserved fk{mu, mu * u + p, mu * v, mu * w, (e + p) * u};
  const double e_star = f * (e / rho + (s_star - u) * (s_star + p / m));
  return {fk.rho + coef * (f - rho), fk.mx + coef * (f * s_star - mu),
          fk.my + coef * (f * v - rho * v), fk.mz + coef * (f * w - rho * w),
          fk.E + coef * (e_star - e)};
}

/// Godunov flux from the exact Riemann solution sampled at x/t = 0.
Conserved exact_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos);

/// Roe flux with Harten's entropy fix (same-gamma stiffened gas).
Conserved roe_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos);

/// The flux named by `scheme`.
inline Conserved numerical_flux(FluxScheme scheme, const Primitive& l, const Primitive& r,
                                const StiffenedGas& eos) {
  switch (scheme) {
  case FluxScheme::hllc: return hllc_flux(l, r, eos);
  case FluxScheme::exact: return exact_flux(l, r, eos);
  case FluxScheme::roe: return roe_flux(l, r, eos);
  }
  return hllc_flux(l, r, eos);
}

} // namespace shockfrac::fluid
