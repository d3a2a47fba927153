// Eq. 22, K, Eq. 24 and Eq. 25 (physics.md 2.4).
#include "waveform/eq22_model.hpp"

#include "core/error.hpp"
#include "waveform/numerics.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <vector>

namespace shockfrac::waveform {
namespace {

// Sampling of [0, 1): geometric from 1e-9 (resolves any rise, however short) plus uniform.
const std::vector<double>& sample_grid() {
  static const std::vector<double> grid = [] {
    std::vector<double> g;
    constexpr int geometric = 3000, uniform = 3000;
    g.reserve(geometric + uniform + 1);
    g.push_back(0.0);
    for (int k = 0; k < geometric; ++k) g.push_back(1e-9 * std::pow(1e9, k / double(geometric)));
    for (int k = 1; k < uniform; ++k) g.push_back(k / double(uniform));
    std::sort(g.begin(), g.end());
    return g;
  }();
  return grid;
}

} // namespace

void validate(const Eq22Params& params) {
  if (!std::isfinite(params.alpha))
    throw InputError(
        fmt::format("waveform.alpha: expected a finite number, got {:g}", params.alpha));
  if (!(params.beta >= 1.0) || !std::isfinite(params.beta))
    throw InputError(fmt::format("waveform.beta: expected beta >= 1, got {:g}", params.beta));
  if (!(params.t1 > 0.0) || !std::isfinite(params.t1))
    throw InputError(fmt::format("waveform.t1: expected t1_bar > 0, got {:g}", params.t1));
}

double eq22_bracket(const Eq22Params& params, double tau) {
  const double poly = ((params.beta - 1.0) * tau - params.beta) * tau + 1.0;
  return -std::expm1(-tau / params.t1) * std::exp(-params.alpha * tau) * poly;
}

double eq22_rise_time_bar(const Eq22Params& params) {
  const auto& grid = sample_grid();
  std::size_t best = 0;
  double best_value = -1.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double v = eq22_bracket(params, grid[i]);
    if (v > best_value) best_value = v, best = i;
  }
  const double lo = best > 0 ? grid[best - 1] : 0.0;
  const double hi = best + 1 < grid.size() ? grid[best + 1] : 1.0;
  return golden_max([&](double tau) { return eq22_bracket(params, tau); }, lo, hi);
}

double eq22_K(const Eq22Params& params) {
  const double peak = eq22_bracket(params, eq22_rise_time_bar(params));
  if (!(peak > 0.0))
    throw InputError(
        fmt::format("waveform: Eq. 22 with alpha {}, beta {}, t1 {} has no positive peak",
                    params.alpha, params.beta, params.t1));
  return 1.0 / peak;
}

double eq22_rise_time_bar_approx(const Eq22Params& params) {
  const double s = params.t1 * (params.alpha + params.beta);
  return params.t1 * std::log1p(1.0 / s);
}

double eq22_zero_crossing_bar(const Eq22Params& params) {
  return params.beta > 2.0 ? 1.0 / (params.beta - 1.0) : -1.0;
}

double eq22_pbar(const Eq22Params& params, double K, double tau) {
  if (tau < 0.0 || tau > 1.0) return 0.0;
  return K * eq22_bracket(params, tau);
}

} // namespace shockfrac::waveform
