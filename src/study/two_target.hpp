// Two-target calibration (physics.md 6.7, issue 13): (s, alpha_bar, and l when the case is
// regularised) such that a shot sequence fractures first in the measured shot at the measured
// location, and a single shot does not fracture. Every run is a sequence of max_shots shots that
// stops at fracture; a scan over the grid, then a compass search on the objective below.
#pragma once

#include "study/calibration.hpp"

#include <cstdio>

namespace shockfrac::study {

/// The objective (docs/user-guide.md 6): J = ((x - x_target) / location_tolerance)^2 +
/// (n - n_target)^2, x the fracture location (m) and n the first shot that fractured; one shot
/// off weighs as much as one tolerance of location. Infinity when the run did not fracture within
/// max_shots, or fractured in the first shot although the target is more than one shot.
double two_target_objective(const CalibrationSample& sample, const CalibrationOptions& options);

/// The scan and the search; the best sample is the one of lowest objective. Throws when no run
/// of the scan has a finite objective (widen the ranges).
CalibrationResult calibrate_two_targets(const CalibrationOptions& options, const StudyHost& host,
                                        std::FILE* log);

} // namespace shockfrac::study
