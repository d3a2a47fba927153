// Calibration of the Tuler-Butcher parameters (physics.md 2.5, issue 6): find (s, alpha_bar) that
// bring the predicted fracture location of a case to a measured one, sigma_star and D_c fixed.
// A coarse scan over a grid of (s, log alpha), then bisection in log alpha along the ridge
// location(s, alpha) = target for every s whose scan brackets the target; without a bracket, a
// compass search from the best scanned pair. Runs go through run_study (parallel processes,
// resumable).
#pragma once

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
};

/// One evaluated pair; location empty when the run did not fracture (or failed).
struct CalibrationSample {
  double s = 0, alpha = 0;
  std::optional<double> location;
  std::string stage; // "scan" or "refine N"
};

struct CalibrationResult {
  bool bracketed = false;               // some s has alpha values on both sides of the target
  bool searched = false;                // no bracket: a compass search refined the best pair
  CalibrationSample best;               // the tried pair closest to the target
  double residual = 0;                  // m, best location - target
  std::vector<CalibrationSample> ridge; // per bracketed s, the refined pair
  std::vector<CalibrationSample> samples;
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

/// Runs every batch through run_study with `host` and draws the map with host.plot.
CalibrationResult calibrate(const CalibrationOptions& options, const StudyHost& host,
                            std::FILE* log);

} // namespace shockfrac::study
