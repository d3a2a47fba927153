// Exact-Godunov and Roe fluxes for the stiffened gas (face frame).
#include "fluid/flux.hpp"

#include "fluid/exact_riemann.hpp"

namespace shockfrac::fluid {

Conserved exact_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos) {
  const RiemannSolution s = solve_riemann({l.rho, l.u, l.p}, {r.rho, r.u, r.p}, eos);
  const SampledState at = sample(s, 0.0);
  const Primitive& side = at.left_of_contact ? l : r;
  return physical_flux({at.state.rho, at.state.u, side.v, side.w, at.state.p}, eos);
}

Conserved roe_flux(const Primitive& l, const Primitive& r, const StiffenedGas& eos) {
  const double g = eos.gamma;
  const Conserved fl = physical_flux(l, eos), fr = physical_flux(r, eos);
  const Conserved ul = to_conserved(l, eos), ur = to_conserved(r, eos);
  const double sl = std::sqrt(l.rho), sr = std::sqrt(r.rho);
  const double wl = sl / (sl + sr), wr = 1.0 - wl;
  const double u = wl * l.u + wr * r.u, v = wl * l.v + wr * r.v, w = wl * l.w + wr * r.w;
  const double h = wl * (ul.E + l.p) / l.rho + wr * (ur.E + r.p) / r.rho;
  const double q2 = u * u + v * v + w * w;
  const double c = std::sqrt(std::max((g - 1.0) * (h - 0.5 * q2), 1e-300));
  const double rho = sl * sr;
  const double dp = r.p - l.p, du = r.u - l.u, drho = r.rho - l.rho;
  const double a1 = (dp - rho * c * du) / (2.0 * c * c);
  const double a5 = (dp + rho * c * du) / (2.0 * c * c);
  const double a2 = drho - dp / (c * c);
  const double a3 = rho * (r.v - l.v), a4 = rho * (r.w - l.w);
  // Harten's entropy fix on the acoustic eigenvalues.
  auto fix = [&](double lambda) {
    const double delta = 0.1 * c;
    const double a = std::abs(lambda);
    return a < delta ? 0.5 * (a * a / delta + delta) : a;
  };
  const double l1 = fix(u - c), l2 = std::abs(u), l5 = fix(u + c);
  Conserved d;
  d.rho = l1 * a1 + l2 * a2 + l5 * a5;
  d.mx = l1 * a1 * (u - c) + l2 * a2 * u + l5 * a5 * (u + c);
  d.my = (l1 * a1 + l2 * a2 + l5 * a5) * v + l2 * a3;
  d.mz = (l1 * a1 + l2 * a2 + l5 * a5) * w + l2 * a4;
  d.E = l1 * a1 * (h - u * c) + l2 * a2 * 0.5 * q2 + l5 * a5 * (h + u * c) + l2 * (a3 * v + a4 * w);
  return {0.5 * (fl.rho + fr.rho - d.rho), 0.5 * (fl.mx + fr.mx - d.mx),
          0.5 * (fl.my + fr.my - d.my), 0.5 * (fl.mz + fr.mz - d.mz), 0.5 * (fl.E + fr.E - d.E)};
}

} // namespace shockfrac::fluid
