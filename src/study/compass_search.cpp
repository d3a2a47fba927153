// compass_descent: neighbours at +- one step along each searched parameter, best improvement or
// halved steps.
#include "study/compass_search.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::study {

std::vector<CalibrationSample> compass_descent(const SearchBox& box, const CalibrationSample& start,
                                               const SampleCost& cost, double good_enough,
                                               int iterations, const ParameterBatch& evaluate) {
  std::vector<CalibrationSample> tried;
  CalibrationSample best = start;
  double ds = box.s_step, dlog_alpha = box.log_alpha_step, dlog_length = box.log_length_step;
  for (int it = 1; it <= iterations && !(cost(best) <= good_enough); ++it) {
    std::vector<CalibrationParameters> batch;
    const auto add = [&](CalibrationParameters p) {
      p.s = std::clamp(p.s, box.s_min, box.s_max);
      p.alpha = std::clamp(p.alpha, box.alpha_min, box.alpha_max);
      if (dlog_length > 0) p.length = std::clamp(p.length, box.length_min, box.length_max);
      const auto same = [&](const CalibrationParameters& q) {
        return q.s == p.s && q.alpha == p.alpha && q.length == p.length;
      };
      if (same(best.parameters()) || std::any_of(batch.begin(), batch.end(), same)) return;
      batch.push_back(p);
    };
    const CalibrationParameters at = best.parameters();
    if (ds > 0) {
      add({at.s - ds, at.alpha, at.length});
      add({at.s + ds, at.alpha, at.length});
    }
    add({at.s, at.alpha * std::exp(-dlog_alpha), at.length});
    add({at.s, at.alpha * std::exp(dlog_alpha), at.length});
    if (dlog_length > 0) {
      add({at.s, at.alpha, at.length * std::exp(-dlog_length)});
      add({at.s, at.alpha, at.length * std::exp(dlog_length)});
    }
    if (batch.empty()) break;
    const auto samples = evaluate(batch, fmt::format("search {}", it));
    tried.insert(tried.end(), samples.begin(), samples.end());
    const CalibrationSample* step = nullptr;
    for (const auto& c : samples)
      if (cost(c) < cost(step ? *step : best)) step = &c;
    if (step) {
      best = *step;
    } else {
      ds *= 0.5;
      dlog_alpha *= 0.5;
      dlog_length *= 0.5;
    }
  }
  return tried;
}

} // namespace shockfrac::study
