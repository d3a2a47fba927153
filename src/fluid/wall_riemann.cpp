// Closed-form one-sided Riemann problem (physics.md 3.2; verification.md 1).
#include "fluid/wall_riemann.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::fluid {

WallStar wall_riemann(const State1D& state, double u_w, const StiffenedGas& eos) {
  return wall_riemann(state, u_w, eos, -std::numeric_limits<double>::infinity());
}

WallStar wall_riemann(const State1D& state, double u_w, const StiffenedGas& eos, double p_min) {
  const double g = eos.gamma;
  const double pbar = state.p + eos.p_inf;
  if (!eos.admissible(state.rho, state.p) || !std::isfinite(state.u) || !std::isfinite(u_w))
    throw NumericalError(fmt::format("wall Riemann problem: inadmissible state (rho {:.6g} kg/m3, "
                                     "u {:.6g} m/s, p {:.6g} Pa) or wall velocity {:.6g} m/s",
                                     state.rho, state.u, state.p, u_w));
  const double du = state.u - u_w;
  WallStar w;
  if (du > 0.0) {
    // Reflected shock: (p* - p)^2 A = du^2 (p* + p_inf + B), solved in closed form.
    const double t = 0.5 * (g + 1.0) * state.rho * du * du;
    w.p = state.p + 0.5 * t + std::sqrt(0.25 * t * t + 2.0 * g * t * pbar / (g + 1.0));
    const double ratio = (w.p + eos.p_inf) / pbar;
    const double m = (g - 1.0) / (g + 1.0);
    w.rho = state.rho * (ratio + m) / (m * ratio + 1.0);
    // Mass conservation across the shock: S = (rho* u_w - rho u) / (rho* - rho).
    w.wave_speed = (w.rho * u_w - state.rho * state.u) / (w.rho - state.rho);
    w.shock = true;
  } else {
    const double c = eos.sound_speed(state.rho, state.p);
    w.wave_speed = state.u - c;
    w.shock = false;
    const double bracket = 1.0 + 0.5 * (g - 1.0) / c * du;
    if (du == 0.0) {
      w.p = state.p; // exactly the resting state
      w.rho = state.rho;
    } else if (bracket > 0.0) {
      w.p = pbar * std::pow(bracket, 2.0 * g / (g - 1.0)) - eos.p_inf;
      w.rho = state.rho * std::pow((w.p + eos.p_inf) / pbar, 1.0 / g);
    } else if (p_min > -eos.p_inf) {
      w.p = -eos.p_inf; // vacuum: the floor below holds it at p_min
    } else {
      throw NumericalError(fmt::format("wall Riemann problem: vacuum (cavitation) behind a wall "
                                       "receding at {:.6g} m/s from fluid moving at {:.6g} m/s "
                                       "(limit {:.6g} m/s)",
                                       u_w, state.u, state.u + 2.0 * c / (g - 1.0)));
    }
  }
  // physics.md 6.3: the star pressure is held at >= p_min, on the isentrope through the state.
  if (!(w.p >= p_min)) {
    w.p = p_min;
    w.floored = true;
    w.rho = state.rho * std::pow((p_min + eos.p_inf) / pbar, 1.0 / g);
  }
  return w;
}

} // namespace shockfrac::fluid
