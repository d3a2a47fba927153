// Calibration of the Tuler-Butcher parameters (physics.md 2.5 and 6.7, issues 6 and 13).
// One target (the fracture location of one shot): a coarse scan over a grid of (s, log alpha),
// then bisection in log alpha along the ridge location(s, alpha) = target for every s whose scan
// brackets the target; without a bracket, a compass search from the best scanned pair.
// Two targets (location and shots-to-fracture, two_target.hpp): a scan of shot sequences over
// (s, log alpha[, log l]) and a compass search on their objective. Runs go through run_study
// (parallel processes, resumable); no parameter set is run twice.
#pragma once

#include "study/calibration_sample.hpp"
#include "study/study_host.hpp"

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shockfrac::study {

struct CalibrationOptions {
  std::filesystem::path base;   // case file
  std::vector<std::string> set; // overrides for every run
  double target = 7.6e-3;       // m, measured fracture location (distance from the proximal face)
  double s_min = 1.5, s_max = 4.0; // physics.md 2.5's scanned ranges
  int s_points = 6;
  double alpha_min = 1e-6, alpha_max = 1e-5; // Pa^-1 s^(-1/s), scanned log-uniformly
  int alpha_points = 6;
  int iterations = 6; // bisection steps along the ridge, or compass-search steps
  std::filesystem::path dir = "out/calibration";
  int jobs = 0;
  // Two targets (physics.md 6.7): 0 calibrates the location of one shot only.
  int target_shots = 0;                // the measured shots to first fracture
  int max_shots = 0;                   // shots per run (stopping at fracture); 0: 2 target_shots
  double location_tolerance = 0.34e-3; // m, the objective's location scale (two_target.hpp)
  // The nonlocal length l (m), scanned log-uniformly when the case is regularised; 0 points:
  // l/2 to 2 l of the case, 3 points.
  double length_min = 0, length_max = 0;
  int length_points = 0;
};

struct CalibrationResult {
  bool bracketed = false;                 // some s has alpha values on both sides of the target
  bool searched = false;                  // a compass search refined the best pair
  CalibrationSample best;                 // the tried pair closest to the target(s)
  double residual = 0;                    // m, best location - target
  std::vector<CalibrationSample> ridge;   // per bracketed s, the refined pair
  std::vector<CalibrationSample> samples; // every distinct set run, in the order first run
  int reused = 0;                         // sets a stage asked for that an earlier one had run
  // Two targets only:
  std::optional<int> shots_residual; // best first_shot - target_shots
  double objective = 0;              // of the best sample (two_target.hpp)
  bool length_searched = false;      // l was one of the parameters
  std::filesystem::path csv, map_png;
};

/// Runs one batch of (s, alpha) pairs; `stage` names it ("search 2").
using BatchEvaluator = std::function<std::vector<CalibrationSample>(
    const std::vector<std::pair<double, double>>& pairs, const std::string& stage)>;

/// Compass search for |location - target| in (s, log alpha) within the options' ranges: from
/// `start`, the four neighbours at half the scan spacing; move to the best one that is closer to
/// the target, else halve the steps. Stops after options.iterations batches or within 1 um.
/// Returns every sample tried (runs that did not fracture count as no improvement).
std::vector<CalibrationSample> compass_search(const CalibrationOptions& options,
                                              const CalibrationSample& start,
                                              const BatchEvaluator& evaluate);

/// Runs every batch through run_study with `host` and draws the map with host.plot; with
/// options.target_shots > 0 the two-target calibration. Throws Interrupted when the host
/// reports SIGINT or SIGTERM (the runs finished so far are kept for the resumed calibration).
CalibrationResult calibrate(const CalibrationOptions& options, const StudyHost& host,
                            std::FILE* log);

} // namespace shockfrac::study
