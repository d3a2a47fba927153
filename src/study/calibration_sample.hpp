// One evaluated parameter set of a calibration (physics.md 2.5, 6.7): the Tuler-Butcher s and
// alpha_bar, the nonlocal length l when it is searched, and what the run predicted.
#pragma once

#include <optional>
#include <string>

namespace shockfrac::study {

/// A point of the calibration's parameter space: alpha in Pa^-1 s^(-1/s), length in m (0: the
/// case's own, not searched).
struct CalibrationParameters {
  double s = 0, alpha = 0, length = 0;
};

/// One evaluated pair; location empty when the run did not fracture (or failed).
struct CalibrationSample {
  double s = 0, alpha = 0;
  std::optional<double> location; // m, fracture.location_x
  std::string stage;              // "scan", "refine N" or "search N": where it was first run
  std::optional<int> first_shot;  // shot sequences: the first shot that fractured, if any
  double length = 0;              // m, as in CalibrationParameters

  CalibrationParameters parameters() const { return {s, alpha, length}; }
};

} // namespace shockfrac::study
