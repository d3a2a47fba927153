// What a case's measured traces are taken as (physics.md 2.3): their span, peak and onset, for the
// `check` report and the run log; a warning when a trace seems to start with an untrimmed baseline.
#pragma once

#include "io/case_options.hpp"

#include <string>
#include <vector>

namespace shockfrac::run {

/// One line per trace of the case (shock.waveform, solid.load.waveform); empty without traces.
std::vector<std::string> trace_report(const io::CaseOptions& options);

/// A warning per trace without an onset whose rise comes after more than 2 % of its span.
std::vector<std::string> trace_warnings(const io::CaseOptions& options);

} // namespace shockfrac::run
