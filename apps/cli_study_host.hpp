// How `shockfrac study` and `shockfrac calibrate` launch their runs and draw their plots.
#pragma once

#include "study/study_host.hpp"

namespace shockfrac::app {

/// Each run is `shockfrac run CASE --out DIR --overwrite --quiet --set ...` of this very
/// program (/proc/self/exe); plots go through run_plot_script; the interruption is the one
/// core::catch_interrupts notes.
study::StudyHost cli_study_host();

} // namespace shockfrac::app
