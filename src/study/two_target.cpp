// calibrate_two_targets: shot sequences on a grid of (s, log alpha[, log l]), then compass
// descent on two_target_objective from the best scanned set.
#include "study/two_target.hpp"

#include "core/error.hpp"
#include "io/case.hpp"
#include "study/calibration_output.hpp"
#include "study/calibration_runs.hpp"
#include "study/compass_search.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::study {
namespace {

struct LengthScan {
  bool searched = false; // the case is regularised (nonlocal)
  double min = 0, max = 0;
  int points = 1;
};

// From the case: l is a parameter only of the nonlocal model (physics.md 6.1).
LengthScan length_scan(const CalibrationOptions& o) {
  const io::CaseOptions c = io::load_case(o.base, o.set);
  if (!c.solid) throw InputError("calibrate: the case has no solid (no damage to calibrate)");
  const auto& reg = c.solid->damage.regularization;
  if (reg.type != solid::Regularization::nonlocal) {
    if (o.length_points > 0)
      throw InputError(
          "--length: the case's damage is local (solid.damage.regularization.type: local); "
          "expected no --length, or a nonlocal case");
    return {};
  }
  if (o.length_points <= 0) return {true, 0.5 * reg.length, 2.0 * reg.length, 3};
  if (!(o.length_min > 0 && o.length_max >= o.length_min))
    throw InputError(fmt::format("--length: expected 0 < min <= max, got {} m and {} m",
                                 o.length_min, o.length_max));
  return {true, o.length_min, o.length_max, o.length_points};
}

double log_point(double lo, double hi, int i, int n) {
  return n == 1 ? lo : lo * std::pow(hi / lo, double(i) / (n - 1));
}

} // namespace

double two_target_objective(const CalibrationSample& c, const CalibrationOptions& o) {
  if (!c.location || !c.first_shot) return std::numeric_limits<double>::infinity();
  if (o.target_shots > 1 && *c.first_shot == 1) return std::numeric_limits<double>::infinity();
  const double dx = (*c.location - o.target) / o.location_tolerance;
  const double dn = *c.first_shot - o.target_shots;
  return dx * dx + dn * dn;
}

CalibrationResult calibrate_two_targets(const CalibrationOptions& o, const StudyHost& host,
                                        std::FILE* log) {
  if (!(o.location_tolerance > 0))
    throw InputError(fmt::format("--location-tolerance: expected a positive length, got {} m",
                                 o.location_tolerance));
  const int max_shots = o.max_shots > 0 ? o.max_shots : 2 * o.target_shots;
  if (max_shots < o.target_shots)
    throw InputError(fmt::format("--max-shots: expected at least --shots ({}), got {}",
                                 o.target_shots, max_shots));
  const LengthScan l = length_scan(o);
  CalibrationRuns runs({o.base, o.set, o.dir, o.jobs, max_shots, l.searched}, host, log);

  std::vector<CalibrationParameters> grid;
  for (int i = 0; i < o.s_points; ++i)
    for (int j = 0; j < o.alpha_points; ++j)
      for (int k = 0; k < l.points; ++k)
        grid.push_back(
            {o.s_points == 1 ? o.s_min : o.s_min + (o.s_max - o.s_min) * i / (o.s_points - 1),
             log_point(o.alpha_min, o.alpha_max, j, o.alpha_points),
             l.searched ? log_point(l.min, l.max, k, l.points) : 0.0});
  const auto scanned = runs.run(grid, "scan");
  const SampleCost cost = [&](const CalibrationSample& c) { return two_target_objective(c, o); };
  const CalibrationSample* start = &scanned.front();
  for (const auto& c : scanned)
    if (cost(c) < cost(*start)) start = &c;
  if (!std::isfinite(cost(*start)))
    throw Error(fmt::format(
        "calibrate: no run of the scan fractured {}within {} shots; widen the ranges (runs in {})",
        o.target_shots > 1 ? "after the first shot and " : "", max_shots, o.dir.string()));

  SearchBox box;
  box.s_min = o.s_min, box.s_max = o.s_max;
  box.s_step = o.s_points > 1 ? 0.5 * (o.s_max - o.s_min) / (o.s_points - 1) : 0.0;
  box.alpha_min = o.alpha_min, box.alpha_max = o.alpha_max;
  box.log_alpha_step = 0.5 * std::log(o.alpha_max / o.alpha_min) / (o.alpha_points - 1);
  box.length_min = l.min, box.length_max = l.max;
  box.log_length_step = l.points > 1 ? 0.5 * std::log(l.max / l.min) / (l.points - 1) : 0.0;
  const double one_micron = std::pow(1e-6 / o.location_tolerance, 2);
  const auto searched =
      compass_descent(box, *start, cost, one_micron, o.iterations,
                      [&](const std::vector<CalibrationParameters>& batch,
                          const std::string& stage) { return runs.run(batch, stage); });

  CalibrationResult result;
  result.searched = !searched.empty();
  result.length_searched = l.searched;
  result.samples = runs.samples();
  result.reused = runs.reused();
  result.best = *start;
  for (const auto& c : result.samples)
    if (cost(c) < cost(result.best)) result.best = c;
  result.objective = cost(result.best);
  result.residual = *result.best.location - o.target;
  result.shots_residual = *result.best.first_shot - o.target_shots;
  write_calibration_outputs(o, result, host, log);
  return result;
}

} // namespace shockfrac::study
