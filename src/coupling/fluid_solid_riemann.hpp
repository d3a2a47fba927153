// The fluid side of the FIVER embedded boundary (physics.md 3.2; verification.md 1): the star
// state of a fluid cell against the moving wall (the fluid's one-sided Riemann problem,
// fluid/wall_riemann) and the pointwise flux through a grid face crossed by the solid surface.
// No grid, no mesh: plain values, SI units.
#pragma once

#include "core/vec3.hpp"
#include "coupling/coupling_options.hpp"
#include "fluid/stiffened_gas.hpp"
#include "fluid/wall_riemann.hpp"

namespace shockfrac::coupling {

/// Euler flux of a state (velocity in the global frame) along the unit direction `e`, per area
/// and time: mass, momentum (global frame), energy.
fluid::Conserved euler_flux(const fluid::Primitive& q, const Vec3& e, const StiffenedGas& eos);

/// Lower bound of theta in the second-order (enhanced) form W_mid = W_i + (W* - W_i) / (2 theta):
/// at most a factor 2 of extrapolation beyond the wall.
inline constexpr double theta_min = 0.25;

/// The data of one crossed face, seen from its fluid cell i.
struct CrossedFace {
  Vec3 n_wall{};       // unit normal of the surface at the crossing, out of the solid
  double u_wall = 0.0; // solid velocity at the crossing . n_wall (m/s)
  double theta = 0.5;  // |x_G - x_i| / |x_j - x_i|, in (0, 1]
  Vec3 e_face{};       // unit direction of the face normal n_ij (from cell i to cell j)
};

/// The FIVER star state W* = (rho*, tangential part of V_i + u_w n, p*) of fluid cell state `q`.
/// p_min: the cavitation cut-off's floor of star pressures (Pa; -infinity: none, vacuum
/// throws NumericalError).
fluid::Primitive wall_star(const fluid::Primitive& q, const CrossedFace& face,
                           const StiffenedGas& eos, double p_min,
                           fluid::WallStar* star_out = nullptr);

/// Flux F(W) . e_face through the crossed face, first order (W = W*) or second order (the
/// enhanced W_mid, falling back to W* when W_mid is inadmissible or below p_min). At rest
/// against a resting wall this is exactly (0, p e_face, 0).
fluid::Conserved interface_flux(const fluid::Primitive& q, const CrossedFace& face,
                                InterfaceOrder order, const StiffenedGas& eos, double p_min,
                                fluid::WallStar* star_out = nullptr);

} // namespace shockfrac::coupling
