// Shared helpers of the solid verification tests: smooth pulses and pressure-driven runs.
#pragma once

#include "solid/solid_model.hpp"

#include <cmath>
#include <functional>
#include <numbers>

namespace shockfrac::solid::verify {

/// p(t) = P sin^2(pi t / T) for 0 <= t <= T, else 0 (Pa).
inline double sin2_pulse(double t, double P, double T) {
  if (t <= 0.0 || t >= T) return 0.0;
  const double s = std::sin(std::numbers::pi * t / T);
  return P * s * s;
}

/// Steps the model to t_end with the stable step, loading `faces` with p(t) (the load at the start
/// of each step), calling observe(model) after every step.
inline void run_pressure(SolidModel& model, std::string_view faces,
                         const std::function<double(double)>& p, double t_end,
                         const std::function<void(const SolidModel&)>& observe) {
  const double dt = model.stable_dt();
  while (model.time() < t_end - 1e-3 * dt) {
    model.set_uniform_pressure(faces, p(model.time()));
    model.step(dt);
    observe(model);
  }
}

} // namespace shockfrac::solid::verify
