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

double riemann_normal_velocity(const fluid::Primitive& q, const CrossedFace& face) {
  // n points from the fluid into the solid: minus the surface's outward normal.
  const Vec3& n = face.n_wall;
  const Vec3& e = face.e_face;
  const double u_l = -(q.u * n[0] + q.v * n[1] + q.w * n[2]);
  const double u_w = -face.u_wall;
  const double u_e = q.u * e[0] + q.v * e[1] + q.w * e[2];
  const double n_e = -(n[0] * e[0] + n[1] * e[1] + n[2] * e[2]);
  // docs/model.md 7.2.2, "Corners": the face's damping Z (u_L - u_w)(u_e - u_w n . e) >= 0.
  return (u_l - u_w) * (u_e - u_w * n_e) > 0.0 ? u_l : u_w;
}

fluid::Primitive wall_star(const fluid::Primitive& q, const CrossedFace& face,
                           const StiffenedGas& eos, double p_min, fluid::WallStar* star_out) {
  // n points from the fluid into the solid: minus the surface's outward normal.
  const Vec3 n{-face.n_wall[0], -face.n_wall[1], -face.n_wall[2]};
  const double u_l = q.u * n[0] + q.v * n[1] + q.w * n[2];
  const double u_w = -face.u_wall;
  const fluid::WallStar s =
      fluid::wall_riemann({q.rho, riemann_normal_velocity(q, face), q.p}, u_w, eos, p_min);
  if (star_out) *star_out = s;
  Vec3 tangential{q.u - u_l * n[0], q.v - u_l * n[1], q.w - u_l * n[2]};
  if (face.corner) { // docs/model.md 7.2.2, "Corners": no slip through the face
    // m: e's part along the wall; removing the slip along m leaves W* . e = u_w n . e.
    const Vec3& e = face.e_face;
    const double n_e = n[0] * e[0] + n[1] * e[1] + n[2] * e[2];
    const Vec3 m{e[0] - n_e * n[0], e[1] - n_e * n[1], e[2] - n_e * n[2]};
    const double m2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
    if (m2 > 1e-24) {
      const double k = (tangential[0] * m[0] + tangential[1] * m[1] + tangential[2] * m[2]) / m2;
      for (int d = 0; d < 3; ++d) tangential[d] -= k * m[d];
    }
  }
  return {s.rho, tangential[0] + u_w * n[0], tangential[1] + u_w * n[1], tangential[2] + u_w * n[2],
          s.p};
}

namespace {

// a + k (b - a), component by component.
fluid::Primitive along(const fluid::Primitive& a, const fluid::Primitive& b, double k) {
  return {a.rho + k * (b.rho - a.rho), a.u + k * (b.u - a.u), a.v + k * (b.v - a.v),
          a.w + k * (b.w - a.w), a.p + k * (b.p - a.p)};
}

// The van Leer mean of two slopes: 2 a b / (a + b), 0 where they differ in sign.
double van_leer(double a, double b) {
  return a * b > 0.0 ? 2.0 * a * b / (a + b) : 0.0;
}

} // namespace

fluid::Primitive crossing_state(const fluid::Primitive& q, const CrossedFace& face,
                                const StiffenedGas& eos) {
  if (!face.behind || !face.two_behind) return q;
  const fluid::Primitive& k = *face.behind;
  const fluid::Primitive& k2 = *face.two_behind;
  const double t = face.theta;
  fluid::Primitive g{
      q.rho + t * van_leer(q.rho - k.rho, k.rho - k2.rho),
      q.u + t * van_leer(q.u - k.u, k.u - k2.u), q.v + t * van_leer(q.v - k.v, k.v - k2.v),
      q.w + t * van_leer(q.w - k.w, k.w - k2.w), q.p + t * van_leer(q.p - k.p, k.p - k2.p)};
  // The normal velocity's increment only in part, (n . e)^8 of it (docs/model.md 7.2.2): along an
  // edge oblique to the wall its extrapolation takes away the damping the star's u_L - u_w gives
  // and the wall modes grow (EmbeddedWallStability).
  const Vec3& n = face.n_wall;
  const double ne = n[0] * face.e_face[0] + n[1] * face.e_face[1] + n[2] * face.e_face[2];
  const double ne2 = ne * ne;
  const double drop = (1.0 - ne2 * ne2 * ne2 * ne2) *
                      ((g.u - q.u) * n[0] + (g.v - q.v) * n[1] + (g.w - q.w) * n[2]);
  g.u -= drop * n[0], g.v -= drop * n[1], g.w -= drop * n[2];
  return eos.admissible(g.rho, g.p) ? g : q;
}

fluid::Primitive face_state(const fluid::Primitive& q, const fluid::Primitive& star,
                            const CrossedFace& face) {
  // x_k, x_i, the face and x_G lie at -1, 0, 1/2 and theta cell widths along e_face.
  if (face.behind) return along(*face.behind, star, 1.5 / (1.0 + face.theta));
  return along(q, star, 0.5 / std::max(face.theta, theta_min));
}

fluid::Conserved interface_flux(const fluid::Primitive& q, const CrossedFace& face,
                                InterfaceOrder order, const StiffenedGas& eos, double p_min,
                                fluid::WallStar* star_out) {
  fluid::WallStar s;
  if (order == InterfaceOrder::first) {
    const fluid::Primitive star = wall_star(q, face, eos, p_min, &s);
    if (star_out) *star_out = s;
    return euler_flux(star, face.e_face, eos);
  }
  const fluid::Primitive star = wall_star(crossing_state(q, face, eos), face, eos, p_min, &s);
  if (star_out) *star_out = s;
  if (face.corner) return euler_flux(star, face.e_face, eos);
  const fluid::Primitive mid = face_state(q, star, face);
  if (!eos.admissible(mid.rho, mid.p)) return euler_flux(star, face.e_face, eos);
  if (!(mid.p >= p_min)) { // physics.md 6.3: below the floor, W* instead
    if (star_out) star_out->floored = true;
    return euler_flux(star, face.e_face, eos);
  }
  return euler_flux(mid, face.e_face, eos);
}

} // namespace shockfrac::coupling
