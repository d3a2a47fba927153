// Compass search of a calibration (physics.md 2.5, 6.7) in (s, log alpha) and, when it is
// searched, log l: from a start, the neighbours at the current steps; move to the best one that
// lowers the cost, else halve the steps.
#pragma once

#include "study/calibration_sample.hpp"

#include <functional>
#include <string>
#include <vector>

namespace shockfrac::study {

/// The ranges and the first steps (a step of 0 keeps that parameter fixed).
struct SearchBox {
  double s_min = 0, s_max = 0, s_step = 0;
  double alpha_min = 0, alpha_max = 0, log_alpha_step = 0;
  double length_min = 0, length_max = 0, log_length_step = 0; // m
};

/// A sample's cost: lower is better; infinity counts as no improvement (no fracture).
using SampleCost = std::function<double(const CalibrationSample&)>;

/// Runs one batch of parameter sets; `stage` names it ("search 2").
using ParameterBatch = std::function<std::vector<CalibrationSample>(
    const std::vector<CalibrationParameters>& batch, const std::string& stage)>;

/// At most `iterations` batches; stops once the best cost is <= `good_enough`. Every neighbour
/// is clamped into the box, and neither the current point nor a repeat is asked for twice within
/// a batch. Returns every sample the batches returned, in order.
std::vector<CalibrationSample> compass_descent(const SearchBox& box, const CalibrationSample& start,
                                               const SampleCost& cost, double good_enough,
                                               int iterations, const ParameterBatch& evaluate);

} // namespace shockfrac::study
