// Exact stiffened-gas Riemann solver: pressure functions, Newton on p*, sampling.
#include "fluid/exact_riemann.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::fluid {
namespace {

struct PressureFunction {
  double f = 0.0;
  double df = 0.0;
};

// Toro's f_K(p) and its derivative for the stiffened gas (all pressures shifted by p_inf).
PressureFunction pressure_function(double p, const State1D& s, const StiffenedGas& eos) {
  const double g = eos.gamma;
  const double pk = s.p + eos.p_inf;
  const double pp = p + eos.p_inf;
  if (p > s.p) {
    const double a = 2.0 / ((g + 1.0) * s.rho);
    const double b = (g - 1.0) / (g + 1.0) * pk;
    const double q = std::sqrt(a / (pp + b));
    return {(p - s.p) * q, q * (1.0 - 0.5 * (p - s.p) / (pp + b))};
  }
  const double c = eos.sound_speed(s.rho, s.p);
  const double ratio = pp / pk;
  const double e = (g - 1.0) / (2.0 * g);
  return {2.0 * c / (g - 1.0) * (std::pow(ratio, e) - 1.0),
          std::pow(ratio, -(g + 1.0) / (2.0 * g)) / (s.rho * c)};
}

std::string describe(const State1D& s) {
  return fmt::format("(rho {:.6g} kg/m3, u {:.6g} m/s, p {:.6g} Pa)", s.rho, s.u, s.p);
}

double star_density(const State1D& s, const StiffenedGas& eos, double p_star, bool shock) {
  const double g = eos.gamma;
  const double ratio = (p_star + eos.p_inf) / (s.p + eos.p_inf);
  if (shock) {
    const double m = (g - 1.0) / (g + 1.0);
    return s.rho * (ratio + m) / (m * ratio + 1.0);
  }
  return s.rho * std::pow(ratio, 1.0 / g);
}

// Shock speed of the wave on side `sign` (-1 left, +1 right).
double shock_speed(const State1D& s, const StiffenedGas& eos, double p_star, double sign) {
  const double g = eos.gamma;
  const double c = eos.sound_speed(s.rho, s.p);
  const double ratio = (p_star + eos.p_inf) / (s.p + eos.p_inf);
  return s.u + sign * c * std::sqrt((g + 1.0) / (2.0 * g) * ratio + (g - 1.0) / (2.0 * g));
}

} // namespace

RiemannSolution solve_riemann(const State1D& left, const State1D& right,
                              const StiffenedGas& eos_left, const StiffenedGas& eos_right) {
  if (!eos_left.admissible(left.rho, left.p) || !std::isfinite(left.u) ||
      !eos_right.admissible(right.rho, right.p) || !std::isfinite(right.u))
    throw NumericalError("exact Riemann solver: inadmissible data, left " + describe(left) +
                         ", right " + describe(right));
  RiemannSolution s;
  s.left = left;
  s.right = right;
  s.eos_left = eos_left;
  s.eos_right = eos_right;

  const double p_min = -std::min(eos_left.p_inf, eos_right.p_inf);
  const double du = right.u - left.u;
  auto f = [&](double p) {
    const PressureFunction fl = pressure_function(p, left, eos_left);
    const PressureFunction fr = pressure_function(p, right, eos_right);
    return PressureFunction{fl.f + fr.f + du, fl.df + fr.df};
  };
  // Vacuum: even p* = p_min cannot close the gap between the two rarefactions.
  if (f(p_min).f >= 0.0)
    throw NumericalError("exact Riemann solver: vacuum (cavitation) between left " +
                         describe(left) + " and right " + describe(right));

  // Initial guess: PVRS (primitive-variable linearisation), kept inside the admissible range.
  const double cl = eos_left.sound_speed(left.rho, left.p);
  const double cr = eos_right.sound_speed(right.rho, right.p);
  const double scale = std::max({std::abs(left.p - p_min), std::abs(right.p - p_min), 1e-300});
  double p = 0.5 * (left.p + right.p) - 0.125 * du * (left.rho + right.rho) * (cl + cr);
  // Two-rarefaction guess when PVRS predicts expansion on both sides (same EOS only).
  if (p < std::min(left.p, right.p) && eos_left.gamma == eos_right.gamma &&
      eos_left.p_inf == eos_right.p_inf) {
    const double g = eos_left.gamma, z = (g - 1.0) / (2.0 * g);
    const double num = cl + cr - 0.5 * (g - 1.0) * du;
    const double den = cl / std::pow(left.p + eos_left.p_inf, z) + cr / std::pow(right.p + eos_left.p_inf, z);
    if (num > 0.0) p = std::pow(num / den, 1.0 / z) - eos_left.p_inf;
  }
  p = std::max(p, p_min + 1e-6 * scale);

  constexpr int max_iterations = 100;
  for (int it = 1; it <= max_iterations; ++it) {
    const PressureFunction fp = f(p);
    double next = p - fp.f / fp.df;
    if (!(next > p_min)) next = 0.5 * (p + p_min);
    const double change = 2.0 * std::abs(next - p) / std::abs(next + p - 2.0 * p_min);
    p = next;
    s.iterations = it;
    if (change < 1e-15 || fp.f == 0.0) break;
    if (it == max_iterations && change > 1e-12)
      throw NumericalError("exact Riemann solver: Newton did not converge for left " +
                           describe(left) + ", right " + describe(right));
  }
  s.p_star = p;
  const double fl = pressure_function(p, left, eos_left).f;
  const double fr = pressure_function(p, right, eos_right).f;
  s.u_star = 0.5 * (left.u + right.u) + 0.5 * (fr - fl);
  s.left_shock = p > left.p;
  s.right_shock = p > right.p;
  s.rho_star_left = star_density(left, eos_left, p, s.left_shock);
  s.rho_star_right = star_density(right, eos_right, p, s.right_shock);
  return s;
}

WaveSpeeds wave_speeds(const RiemannSolution& s) {
  WaveSpeeds w;
  if (s.left_shock) {
    w.left_head = w.left_tail = shock_speed(s.left, s.eos_left, s.p_star, -1.0);
  } else {
    w.left_head = s.left.u - s.eos_left.sound_speed(s.left.rho, s.left.p);
    w.left_tail = s.u_star - s.eos_left.sound_speed(s.rho_star_left, s.p_star);
  }
  if (s.right_shock) {
    w.right_head = w.right_tail = shock_speed(s.right, s.eos_right, s.p_star, 1.0);
  } else {
    w.right_head = s.right.u + s.eos_right.sound_speed(s.right.rho, s.right.p);
    w.right_tail = s.u_star + s.eos_right.sound_speed(s.rho_star_right, s.p_star);
  }
  return w;
}

SampledState sample(const RiemannSolution& s, double xi) {
  const WaveSpeeds w = wave_speeds(s);
  const bool left_side = xi <= s.u_star;
  const State1D& k = left_side ? s.left : s.right;
  const StiffenedGas& eos = left_side ? s.eos_left : s.eos_right;
  const double sign = left_side ? -1.0 : 1.0;  // direction of the wave away from the contact
  const double head = left_side ? w.left_head : w.right_head;
  const double tail = left_side ? w.left_tail : w.right_tail;
  const double rho_star = left_side ? s.rho_star_left : s.rho_star_right;
  const State1D star{rho_star, s.u_star, s.p_star};
  // Distance beyond the wave measured outward from the contact.
  const double outward = sign * xi;
  if (outward >= sign * head) return {k, left_side};
  if (outward <= sign * tail) return {star, left_side};
  // Inside a rarefaction fan.
  const double g = eos.gamma;
  const double ck = eos.sound_speed(k.rho, k.p);
  const double u = 2.0 / (g + 1.0) * (-sign * ck + 0.5 * (g - 1.0) * k.u + xi);
  const double c = 2.0 / (g + 1.0) * (ck - sign * 0.5 * (g - 1.0) * (k.u - xi));
  const double ratio = c / ck;
  const double rho = k.rho * std::pow(ratio, 2.0 / (g - 1.0));
  const double p = (k.p + eos.p_inf) * std::pow(ratio, 2.0 * g / (g - 1.0)) - eos.p_inf;
  return {{rho, u, p}, left_side};
}

} // namespace shockfrac::fluid
