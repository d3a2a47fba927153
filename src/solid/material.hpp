// Linear isotropic elasticity with Tuler-Butcher damage (physics.md 1.2, 1.4): the elastic
// material and the damage law (the case's solid.material and solid.damage embed them), and the
// two together with a nested per-element State. SI units throughout.
#pragma once

#include <algorithm>
#include <cmath>

namespace shockfrac::solid {

/// Tuler-Butcher damage: dD/dt = (alpha (sigma_1 - sigma_star)_+)^s, erosion at D >= D_c.
/// Equivalent integrated form used by other codes: fracture when
/// integral (sigma_1 - sigma_star)_+^s dt >= K_f with K_f = D_c / alpha^s (Pa^s s).
struct TulerButcher {
  double sigma_star = 16.3e6; // Pa, threshold
  double s = 3.5;             // exponent
  double alpha = 4.05e-6;     // Pa^-1 s^(-1/s)
  double D_c = 0.5;           // critical damage (erosion)

  /// 1/s at maximum principal stress sigma1 (Pa).
  double rate(double sigma1) const { return rate(sigma1, sigma_star); }
  /// 1/s with an element's own threshold (statistical specimens, physics.md 6.5).
  double rate(double sigma1, double threshold) const {
    const double x = alpha * (sigma1 - threshold);
    return x > 0.0 ? std::pow(x, s) : 0.0;
  }
  /// Pa^s s: the equivalent K_f = D_c / alpha^s.
  double K_f() const { return D_c / std::pow(alpha, s); }
};

/// Linear isotropic elasticity, BegoStone S3 by default (physics.md 1.2).
struct ElasticMaterial {
  double E = 27.4e9;   // Pa, undamaged Young's modulus E0
  double nu = 0.27;    // Poisson's ratio
  double rho = 1995.0; // kg/m3

  double lambda0() const { return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)); }
  double mu0() const { return E / (2.0 * (1.0 + nu)); }
  /// P-wave speed C_L = sqrt(E (1-nu) / ((1+nu)(1-2nu)) / rho), m/s.
  double C_L() const { return std::sqrt((lambda0() + 2.0 * mu0()) / rho); }
  /// Shear-wave speed, m/s.
  double C_T() const { return std::sqrt(mu0() / rho); }
  /// Bar speed sqrt(E / rho), m/s.
  double c_bar() const { return std::sqrt(E / rho); }
};

struct ElasticDamageMaterial : ElasticMaterial {
  TulerButcher damage{};
  bool damage_enabled = true;    // false: damage model none
  bool degrade_stiffness = true; // E = E0 (1 - D); false: damage is passive (verification)

  /// Per-element state.
  struct State {
    double D = 0.0;           // damage in [0, 1]
    bool eroded = false;      // removed from the model
    double eroded_time = 0.0; // s, when it was removed
    double release = 1.0; // 1, then 1 -> 0 while a failed element (D >= D_c) releases its stress
  };

  /// Factor on (lambda, mu) for a state: (1 - D) (or 1 without stiffness feedback) times the
  /// release factor of a failed element.
  double stiffness_factor(const State& st) const {
    return (degrade_stiffness ? 1.0 - st.D : 1.0) * st.release;
  }
  bool failed(const State& st) const { return st.D >= damage.D_c; }
  /// Advances the damage of one intact element over dt at sigma1; returns true when it fails
  /// (D reaches D_c).
  bool advance_damage(State& st, double sigma1, double dt) const {
    return advance_damage(st, sigma1, dt, damage.sigma_star);
  }
  /// The same with the element's own threshold (Pa).
  bool advance_damage(State& st, double sigma1, double dt, double threshold) const {
    if (!damage_enabled || st.eroded || failed(st) || sigma1 <= threshold) return false;
    st.D = std::min(1.0, st.D + dt * damage.rate(sigma1, threshold));
    return failed(st);
  }
};

} // namespace shockfrac::solid
