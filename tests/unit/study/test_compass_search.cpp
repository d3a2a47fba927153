// The compass search of `shockfrac calibrate` on analytic location maps (no runs): it reaches a
// target inside the ranges, stops at the closest reachable location when the target is out of
// reach, stays within the ranges and treats non-fracturing pairs as no improvement.
#include "study/calibration.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace shockfrac::study;

namespace {

CalibrationOptions ranges(int iterations) {
  CalibrationOptions o;
  o.s_min = 3;
  o.s_max = 4;
  o.s_points = 3;
  o.alpha_min = 2e-6;
  o.alpha_max = 8e-6;
  o.alpha_points = 4;
  o.iterations = iterations;
  o.target = 7.6e-3;
  return o;
}

// A batch evaluator from a location map x(s, alpha) (m; NaN: no fracture), counting batches.
BatchEvaluator from_map(double (*x)(double, double), int& batches, const CalibrationOptions& o) {
  return [x, &batches, o](const std::vector<std::pair<double, double>>& pairs,
                          const std::string& stage) {
    ++batches;
    std::vector<CalibrationSample> out;
    for (const auto& [s, alpha] : pairs) {
      EXPECT_GE(s, o.s_min);
      EXPECT_LE(s, o.s_max);
      EXPECT_GE(alpha, o.alpha_min);
      EXPECT_LE(alpha, o.alpha_max);
      const double v = x(s, alpha);
      out.push_back({s, alpha, std::isnan(v) ? std::nullopt : std::optional<double>(v), stage});
    }
    return out;
  };
}

double best_miss(const std::vector<CalibrationSample>& tried, const CalibrationSample& start,
                 double target) {
  double m = std::abs(*start.location - target);
  for (const auto& c : tried)
    if (c.location) m = std::min(m, std::abs(*c.location - target));
  return m;
}

} // namespace

TEST(CompassSearch, ReachesATargetInsideTheRanges) {
  // A smooth hill whose top (7.8 mm at s = 3.7, alpha = 4.2e-6) lies above the target.
  auto hill = +[](double s, double alpha) {
    const double a = std::log(alpha / 4.2e-6);
    return 7.8e-3 - 1e-3 * ((s - 3.7) * (s - 3.7) + a * a);
  };
  const CalibrationOptions o = ranges(12);
  const CalibrationSample start{3.5, 5.04e-6, hill(3.5, 5.04e-6), "scan"};
  int batches = 0;
  const auto tried = compass_search(o, start, from_map(hill, batches, o));
  EXPECT_LE(batches, 12);
  EXPECT_LT(best_miss(tried, start, o.target), 0.02e-3);
  EXPECT_GT(std::abs(*start.location - o.target), 0.1e-3);
}

TEST(CompassSearch, OutOfReachStopsAtTheClosestLocation) {
  // Location grows with s and with alpha up to the corner (4, 8e-6): 7 mm there, below 7.6.
  auto ramp = +[](double s, double alpha) {
    return 5e-3 + 1e-3 * (s - 3) + 1e-3 * std::log(alpha / 2e-6) / std::log(4.0);
  };
  const CalibrationOptions o = ranges(10);
  const CalibrationSample start{3.5, 5.04e-6, ramp(3.5, 5.04e-6), "scan"};
  int batches = 0;
  const auto tried = compass_search(o, start, from_map(ramp, batches, o));
  EXPECT_NEAR(best_miss(tried, start, o.target), 7.6e-3 - 7e-3, 1e-9);
}

TEST(CompassSearch, PairsWithoutFractureAreNoImprovement) {
  // Fracture only for alpha >= 5e-6; the best location is reached by lowering s.
  auto gated = +[](double s, double alpha) {
    return alpha < 5e-6 ? std::nan("") : 7.6e-3 - 1e-3 * (s - 3.25);
  };
  const CalibrationOptions o = ranges(8);
  const CalibrationSample start{3.5, 5.04e-6, gated(3.5, 5.04e-6), "scan"};
  int batches = 0;
  const auto tried = compass_search(o, start, from_map(gated, batches, o));
  EXPECT_LT(best_miss(tried, start, o.target), 1e-6 + 1e-12);
}
