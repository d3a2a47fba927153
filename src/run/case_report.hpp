// What a case implies before it runs: derived material constants, sizes, time steps, memory.
#pragma once

#include "io/case_options.hpp"

#include <string>

namespace shockfrac::run {

/// A human-readable report (one "name: value" line per item) for `shockfrac check`.
std::string case_report(const io::CaseOptions& options);

} // namespace shockfrac::run
