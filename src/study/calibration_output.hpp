// What a calibration leaves behind: calibration.csv (every set run, its prediction and residuals:
// the map of location and shots-to-fracture over the parameters) and calibration_map.png.
#pragma once

#include "study/calibration.hpp"

#include <cstdio>

namespace shockfrac::study {

/// Writes options.dir/calibration.csv and draws the map with host.plot (plot_calibration.py);
/// sets result.csv and result.map_png (empty when the map could not be drawn).
void write_calibration_outputs(const CalibrationOptions& options, CalibrationResult& result,
                               const StudyHost& host, std::FILE* log);

} // namespace shockfrac::study
