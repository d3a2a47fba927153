// calibrate: scan, bracket, bisect (or compass search) for one target; the two-target
// calibration in two_target.cpp. Every batch of runs is a zipped study (calibration_runs.hpp).
#include "study/calibration.hpp"

#include "core/error.hpp"
#include "study/calibration_output.hpp"
#include "study/calibration_runs.hpp"
#include "study/compass_search.hpp"
#include "study/two_target.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::study {
namespace {

double log_mid(double a, double b) {
  return std::sqrt(a * b);
}

double miss(const CalibrationSample& c, double target) {
  return c.location ? std::abs(*c.location - target) : std::numeric_limits<double>::infinity();
}

void check_ranges(const CalibrationOptions& o) {
  if (o.s_points < 1 || o.alpha_points < 2)
    throw InputError("calibrate: need at least 1 s value and 2 alpha values");
  if (!(o.s_min > 0 && o.s_max >= o.s_min))
    throw InputError("calibrate: expected 0 < s_min <= s_max");
  if (!(o.alpha_min > 0 && o.alpha_max > o.alpha_min))
    throw InputError("calibrate: expected 0 < alpha_min < alpha_max");
  if (o.target_shots < 0)
    throw InputError(
        fmt::format("--shots: expected a number of shots >= 1, got {}", o.target_shots));
  if (o.target_shots == 0 && o.length_points > 0)
    throw InputError("--length: l is searched by the two-target calibration only; expected "
                     "--shots N with it");
}

// The ridge location(s, alpha) = target: per s, bisection in log alpha from the scan's first
// bracket (from low alpha). Sets result.bracketed and result.ridge.
void bisect_ridges(const CalibrationOptions& o, const std::vector<CalibrationSample>& scanned,
                   CalibrationRuns& runs, CalibrationResult& result) {
  struct Bracket {
    double s, lo, hi; // alpha
    double f_lo;      // location(lo) - target
  };
  std::vector<Bracket> brackets;
  for (int i = 0; i < o.s_points; ++i) {
    for (int j = 0; j + 1 < o.alpha_points; ++j) {
      const auto& a = scanned[i * o.alpha_points + j];
      const auto& b = scanned[i * o.alpha_points + j + 1];
      if (!a.location || !b.location) continue;
      const double fa = *a.location - o.target, fb = *b.location - o.target;
      if (fa * fb <= 0) {
        brackets.push_back({a.s, a.alpha, b.alpha, fa});
        break; // the first crossing from low alpha: one ridge point per s
      }
    }
  }
  result.bracketed = !brackets.empty();
  std::vector<CalibrationSample> latest(brackets.size());
  for (int it = 1; it <= o.iterations && !brackets.empty(); ++it) {
    std::vector<CalibrationParameters> mids;
    for (const auto& b : brackets) mids.push_back({b.s, log_mid(b.lo, b.hi), 0.0});
    const auto refined = runs.run(mids, fmt::format("refine {}", it));
    for (std::size_t k = 0; k < brackets.size(); ++k) {
      auto& b = brackets[k];
      if (!refined[k].location) { // no fracture at the midpoint: damage too slow, move up
        b.lo = mids[k].alpha;
        continue;
      }
      latest[k] = refined[k];
      const double f = *refined[k].location - o.target;
      if (f * b.f_lo <= 0)
        b.hi = mids[k].alpha;
      else {
        b.lo = mids[k].alpha;
        b.f_lo = f;
      }
    }
  }
  for (const auto& r : latest)
    if (r.location) result.ridge.push_back(r);
}

SearchBox search_box(const CalibrationOptions& o) {
  SearchBox box;
  box.s_min = o.s_min, box.s_max = o.s_max;
  box.s_step = o.s_points > 1 ? 0.5 * (o.s_max - o.s_min) / (o.s_points - 1) : 0.0;
  box.alpha_min = o.alpha_min, box.alpha_max = o.alpha_max;
  box.log_alpha_step = 0.5 * std::log(o.alpha_max / o.alpha_min) / (o.alpha_points - 1);
  return box;
}

} // namespace

std::vector<CalibrationSample> compass_search(const CalibrationOptions& o,
                                              const CalibrationSample& start,
                                              const BatchEvaluator& evaluate) {
  return compass_descent(
      search_box(o), start, [&](const CalibrationSample& c) { return miss(c, o.target); }, 1e-6,
      o.iterations,
      [&](const std::vector<CalibrationParameters>& batch, const std::string& stage) {
        std::vector<std::pair<double, double>> pairs;
        for (const auto& p : batch) pairs.emplace_back(p.s, p.alpha);
        return evaluate(pairs, stage);
      });
}

CalibrationResult calibrate(const CalibrationOptions& o, const StudyHost& host, std::FILE* log) {
  check_ranges(o);
  if (o.target_shots > 0) return calibrate_two_targets(o, host, log);
  CalibrationRuns runs({o.base, o.set, o.dir, o.jobs, 0, false}, host, log);
  CalibrationResult result;
  std::vector<CalibrationParameters> scan;
  for (int i = 0; i < o.s_points; ++i) {
    const double s =
        o.s_points == 1 ? o.s_min : o.s_min + (o.s_max - o.s_min) * i / (o.s_points - 1);
    for (int j = 0; j < o.alpha_points; ++j)
      scan.push_back(
          {s, o.alpha_min * std::pow(o.alpha_max / o.alpha_min, double(j) / (o.alpha_points - 1)),
           0.0});
  }
  const auto scanned = runs.run(scan, "scan");
  bisect_ridges(o, scanned, runs, result);

  auto closest = [&] {
    const auto& all = runs.samples();
    return *std::min_element(all.begin(), all.end(), [&](const auto& a, const auto& b) {
      return miss(a, o.target) < miss(b, o.target);
    });
  };
  if (!result.bracketed && closest().location) {
    const auto searched = compass_descent(
        search_box(o), closest(), [&](const CalibrationSample& c) { return miss(c, o.target); },
        1e-6, o.iterations,
        [&](const std::vector<CalibrationParameters>& batch, const std::string& stage) {
          return runs.run(batch, stage);
        });
    result.searched = !searched.empty();
  }
  result.samples = runs.samples();
  result.reused = runs.reused();
  result.best = closest();
  if (!result.best.location)
    throw Error(fmt::format(
        "calibrate: no run of the scan fractured; widen the ranges (runs in {})", o.dir.string()));
  result.residual = *result.best.location - o.target;
  write_calibration_outputs(o, result, host, log);
  return result;
}

} // namespace shockfrac::study
