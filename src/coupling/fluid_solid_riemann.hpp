// The fluid side of the FIVER embedded boundary (physics.md 3.2; verification.md 1): the star
// state of a fluid cell against the moving wall (the fluid's one-sided Riemann problem,
// fluid/wall_riemann) and the pointwise flux through a grid face crossed by the solid surface.
// No grid, no mesh: plain values, SI units.
#pragma once

#include "core/vec3.hpp"
#include "coupling/coupling_options.hpp"
#include "fluid/stiffened_gas.hpp"
#include "fluid/wall_riemann.hpp"

#include <optional>

namespace shockfrac::coupling {

/// Euler flux of a state (velocity in the global frame) along the unit direction `e`, per area
/// and time: mass, momentum (global frame), energy.
fluid::Conserved euler_flux(const fluid::Primitive& q, const Vec3& e, const StiffenedGas& eos);

/// Lower bound of theta in the second-order (enhanced) form W_mid = W_i + (W* - W_i) / (2 theta)
/// when cell i has no fluid neighbour behind it: at most a factor 2 of extrapolation.
inline constexpr double theta_min = 0.25;

/// The data of one crossed face, seen from its fluid cell i.
struct CrossedFace {
  Vec3 n_wall{};       // unit normal of the surface at the crossing, out of the solid
  double u_wall = 0.0; // solid velocity at the crossing . n_wall (m/s)
  double theta = 0.5;  // |x_G - x_i| / |x_j - x_i|, in (0, 1]
  Vec3 e_face{};       // unit direction of the face normal n_ij (from cell i to cell j)
  bool corner = false; // cell i is a corner (wall_corners.hpp): nothing but the wall's motion
                       // crosses the face
  // The states of cells k = i - e_face and k2 = i - 2 e_face (behind i on its edge line) when they
  // are fluid (k2 only with k): the second-order form reconstructs the state at the crossing and
  // interpolates to the face from them.
  std::optional<fluid::Primitive> behind, two_behind;
};

/// The left state's normal velocity of the half Riemann problem (m/s, along n into the solid):
/// u_L = V . n, except where the fluid's motion relative to the wall has opposite signs along n
/// and along the face direction e_face; there u_w, the wall at rest relative to the fluid (p* = p).
/// A face then never pulls the fluid in (docs/model.md 7.2.2, "Corners"); on walls along the
/// grid's axes (n . e = 1) u_L always.
double riemann_normal_velocity(const fluid::Primitive& q, const CrossedFace& face);

/// The FIVER star state W* = (rho*, tangential part of V_i + u_w n, p*) of fluid cell state `q`,
/// p* from the half Riemann problem with riemann_normal_velocity. At a corner face the tangential
/// part's component along e_face is dropped, so that W* . e_face = u_w n . e_face (docs/model.md
/// 7.2.2, "Corners"). p_min: the cavitation cut-off's floor of star pressures (Pa; -infinity:
/// none, vacuum throws NumericalError).
fluid::Primitive wall_star(const fluid::Primitive& q, const CrossedFace& face,
                           const StiffenedGas& eos, double p_min,
                           fluid::WallStar* star_out = nullptr);

/// The fluid state at the crossing x_G = x_i + theta h e_face, reconstructed along the edge line
/// (physics.md 3.2): W_G = W_i + theta s, s the van Leer mean of W_i - W_k and W_k - W_k2 per
/// component (0 where they differ in sign), of whose velocity increment along the wall normal n
/// only (n . e_face)^8 is kept (all of it on grid-aligned walls, 6 % at 45 degrees: docs/model.md
/// 7.2.2); W_i when k or k2 is not fluid or W_G is inadmissible.
fluid::Primitive crossing_state(const fluid::Primitive& q, const CrossedFace& face,
                                const StiffenedGas& eos);

/// The state of the second-order form at the face x_i + h/2 e_face (physics.md 3.2), on the
/// edge line through x_k, x_i, x_G: linear between W_k at x_k and W* at x_G,
/// W_k + 3 (W* - W_k) / (2 (1 + theta)) (at most a factor 3/2 of extrapolation, none for
/// theta >= 1/2); without a fluid k, W_i + (W* - W_i) / (2 max(theta, theta_min)).
fluid::Primitive face_state(const fluid::Primitive& q, const fluid::Primitive& star,
                            const CrossedFace& face);

/// Flux F(W) . e_face through the crossed face, first order (W = W* of W_i) or second order
/// (W* of the crossing state, then the face state; W* at a corner face or when the face state is
/// inadmissible or below p_min). At rest against a resting wall this is exactly (0, p e_face, 0).
fluid::Conserved interface_flux(const fluid::Primitive& q, const CrossedFace& face,
                                InterfaceOrder order, const StiffenedGas& eos, double p_min,
                                fluid::WallStar* star_out = nullptr);

} // namespace shockfrac::coupling
