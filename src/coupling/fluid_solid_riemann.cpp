// FIVER star state and face flux (physics.md 3.2; verification.md 1).
#include "coupling/fluid_solid_riemann.hpp"

#include <algorithm>

namespace shockfrac::coupling {

fluid::Conserved euler_flux(const fluid::Primitive& q, const Vec3& e, const StiffenedGas& eos) {
  const double un = q.u * e[0] + q.v * e[1] + q.w * e[2];
  const double energy =
      eos.internal_energy(q.p) + 0.5 * q.rho * (q.u * q.u + q.v * q.v + q.w * q.w);
  return {q.rho * un, q.rho * q.u * un + q.p * e[0], q.rho * q.v * un + q.p * e[1],
          q.rho * q.w * un + q.p * e[2], (energy + q.p) * un};
}

fluid::Primitive wall_star(const fluid::Primitive& q, const CrossedFace& face,
                           const StiffenedGas& eos, double p_min, fluid::WallStar* star_out) {
  // n points from the fluid into the solid: minus the surface's outward normal.
  const Vec3 n{-face.n_wall[0], -face.n_wall[1], -face.n_wall[2]};
  const double u_l = q.u * n[0] + q.v * n[1] + q.w * n[2];
  const double u_w = -face.u_wall;
  const fluid::WallStar s = fluid::wall_riemann({q.rho, u_l, q.p}, u_w, eos, p_min);
  if (star_out) *star_out = s;
  return {s.rho, q.u - u_l * n[0] + u_w * n[0], q.v - u_l * n[1] + u_w * n[1],
          q.w - u_l * n[2] + u_w * n[2], s.p};
}

fluid::Conserved interface_flux(const fluid::Primitive& q, const CrossedFace& face,
                                InterfaceOrder order, const StiffenedGas& eos, double p_min,
                                fluid::WallStar* star_out) {
  fluid::WallStar s;
  const fluid::Primitive star = wall_star(q, face, eos, p_min, &s);
  if (star_out) *star_out = s;
  if (order == InterfaceOrder::first) return euler_flux(star, face.e_face, eos);
  const double k = 0.5 / std::max(face.theta, theta_min);
  const fluid::Primitive mid{q.rho + k * (star.rho - q.rho), q.u + k * (star.u - q.u),
                             q.v + k * (star.v - q.v), q.w + k * (star.w - q.w),
                             q.p + k * (star.p - q.p)};
  if (!eos.admissible(mid.rho, mid.p)) return euler_flux(star, face.e_face, eos);
  if (!(mid.p >= p_min)) { // physics.md 6.3: below the floor, W* instead
    if (star_out) star_out->floored = true;
    return euler_flux(star, face.e_face, eos);
  }
  return euler_flux(mid, face.e_face, eos);
}

} // namespace shockfrac::coupling
