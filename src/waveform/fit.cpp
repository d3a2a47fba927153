// Eq. 22 fits with Eigen's Levenberg-Marquardt and forward-difference Jacobians. Parameters are
// mapped so every trial is admissible: beta = 1 + b^2, t1 = exp(l).
#include "waveform/fit.hpp"

#include "core/error.hpp"
#include "waveform/features.hpp"
#include "waveform/waveform.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

namespace shockfrac::waveform {
namespace {

using Residuals = std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>;

struct Functor {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  int n_inputs, n_values;
  Residuals residuals;
  int inputs() const { return n_inputs; }
  int values() const { return n_values; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    residuals(x, f);
    return f.allFinite() ? 0 : -1;
  }
};

struct Solution {
  Eigen::VectorXd x;
  double rms;
  int evaluations;
  bool converged;
};

Solution minimize(int n, int m, Residuals residuals, Eigen::VectorXd x) {
  Functor functor{n, m, std::move(residuals)};
  Eigen::NumericalDiff<Functor> diff(functor, 1e-7);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Functor>> lm(diff);
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 4000;
  const auto status = lm.minimize(x);
  Eigen::VectorXd f(m);
  functor(x, f);
  const bool ok = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::FtolTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::XtolTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::GtolTooSmall;
  return {x, std::sqrt(f.squaredNorm() / m), static_cast<int>(lm.nfev), ok};
}

Eq22Params unmap(double alpha, double b, double log_t1) {
  return {alpha, 1.0 + b * b, std::exp(log_t1)};
}

// t1 such that Eq. 24 gives rise time tr_bar for alpha + beta = s (bisection in log t1).
double t1_from_rise(double tr_bar, double s) {
  double lo = std::log(1e-9), hi = std::log(0.5);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double t1 = std::exp(mid);
    (t1 * std::log1p(1.0 / (t1 * s)) < tr_bar ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

} // namespace

FitResult fit_trace(const TraceSamples& samples, const TraceFitOptions& options) {
  const Waveform trace = Waveform::trace(samples, Interpolation::linear); // validates
  const double T = options.duration.value_or(trace.duration());
  if (!(T > 0.0)) throw InputError(fmt::format("fit: expected a positive duration, got {}", T));
  const auto& p = samples.p;
  const std::size_t m = p.size();
  std::vector<double> tau(m);
  for (std::size_t i = 0; i < m; ++i) tau[i] = (samples.t[i] - samples.t.front()) / T;
  const auto peak = std::max_element(p.begin(), p.end());
  if (!(*peak > 0.0)) throw InputError("fit: the trace has no positive pressure to fit");
  const double p_ref = options.p_max.value_or(*peak);
  const bool fit_amplitude = !options.p_max;

  // Initial guess: beta from the zero crossing, t1 from the rise time (Eq. 24), alpha by a scan.
  const double tz = trace.zero_crossing() ? *trace.zero_crossing() / T : 2.0;
  const double beta0 = tz < 1.0 ? 1.0 + 1.0 / tz : 1.0;
  const double tr0 = std::max(tau[static_cast<std::size_t>(peak - p.begin())], 1e-6);
  const auto cost = [&](const Eq22Params& q, double amp) {
    const double K = eq22_K(q);
    double c = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const double r = amp * eq22_pbar(q, K, tau[i]) - p[i] / p_ref;
      c += r * r;
    }
    return c;
  };
  Eq22Params best{};
  double best_cost = HUGE_VAL;
  for (double alpha = 0.0; alpha <= 12.0; alpha += 0.5) {
    Eq22Params q{alpha, beta0, t1_from_rise(tr0, alpha + beta0)};
    if (const double c = cost(q, 1.0); c < best_cost) best_cost = c, best = q;
  }
  const int n = fit_amplitude ? 4 : 3;
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
  x[0] = best.alpha, x[1] = std::sqrt(std::max(best.beta - 1.0, 1e-4)), x[2] = std::log(best.t1);
  const auto sol = minimize(
      n, static_cast<int>(m),
      [&](const Eigen::VectorXd& v, Eigen::VectorXd& f) {
        const Eq22Params q = unmap(v[0], v[1], v[2]);
        const double amp = fit_amplitude ? v[3] : 1.0;
        const double K = eq22_K(q);
        for (std::size_t i = 0; i < m; ++i)
          f[static_cast<Eigen::Index>(i)] = amp * eq22_pbar(q, K, tau[i]) - p[i] / p_ref;
      },
      x);
  FitResult r;
  r.params = unmap(sol.x[0], sol.x[1], sol.x[2]);
  r.duration = T;
  r.p_max = p_ref * (fit_amplitude ? sol.x[3] : 1.0);
  r.rms = sol.rms * p_ref / r.p_max;
  r.evaluations = sol.evaluations;
  r.converged = sol.converged;
  return r;
}

FitResult fit_features(const FeatureTargets& targets) {
  validate(targets.initial);
  const bool free_t1 = targets.t_r.has_value();
  const int n = free_t1 ? 3 : 2;
  const int m = int(targets.p_min.has_value()) + int(targets.t_r.has_value()) +
                int(targets.zero_crossing.has_value()) + int(targets.E_p.has_value());
  if (m < n)
    throw InputError(fmt::format(
        "fit: {} target feature(s) given for {} free parameters (alpha, beta{}); give more of "
        "p_min, t_r, zero_crossing, E_p",
        m, n, free_t1 ? ", t1" : ""));
  if (targets.p_min && !(*targets.p_min < 0.0))
    throw InputError("fit: the target tensile peak p_min must be negative");
  Eigen::VectorXd x(n);
  x[0] = targets.initial.alpha;
  x[1] = std::sqrt(std::max(targets.initial.beta - 1.0, 1e-4));
  if (free_t1) x[2] = std::log(targets.initial.t1);
  const double T = targets.duration;
  const auto sol = minimize(
      n, m,
      [&](const Eigen::VectorXd& v, Eigen::VectorXd& f) {
        const Eq22Params q = unmap(v[0], v[1], free_t1 ? v[2] : std::log(targets.initial.t1));
        const Waveform w = Waveform::model(q, T, targets.p_max);
        const WaveformFeatures ft = features(w);
        int k = 0;
        if (targets.p_min) f[k++] = (ft.p_min - *targets.p_min) / targets.p_max;
        if (targets.t_r) f[k++] = (ft.t_r - *targets.t_r) / *targets.t_r;
        if (targets.zero_crossing)
          f[k++] = (ft.zero_crossing.value_or(T) - *targets.zero_crossing) / T;
        if (targets.E_p) {
          const auto e = acoustic_energy(w, targets.diameter, targets.profile, targets.water);
          f[k++] = (e.E_p - *targets.E_p) / *targets.E_p;
        }
      },
      x);
  FitResult r;
  r.params = unmap(sol.x[0], sol.x[1], free_t1 ? sol.x[2] : std::log(targets.initial.t1));
  r.duration = T;
  r.p_max = targets.p_max;
  r.rms = sol.rms;
  r.evaluations = sol.evaluations;
  r.converged = sol.converged;
  return r;
}

} // namespace shockfrac::waveform
