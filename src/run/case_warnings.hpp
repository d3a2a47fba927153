// Sanity checks of a case whose every value is valid (docs/user-guide.md, `check` and `run`):
// errors where it cannot be right (a body outside the grid, an incident pulse overlapping the
// body or outside the domain) and warnings where it is probably wrong (a refined box that does
// not hold the pulse or the body, a fluid spacing that does not resolve the rise of the wave,
// far-field reflections that reach the body before the end, magnitudes far from lithotripsy).
#pragma once

#include "io/case_options.hpp"

#include <string>
#include <vector>

namespace shockfrac::run {

/// One sentence per likely mistake, naming the keys to change; empty for a sound case.
std::vector<std::string> case_warnings(const io::CaseOptions& options);

/// One sentence per impossible geometry, naming the keys; empty for a sound case.
std::vector<std::string> case_errors(const io::CaseOptions& options);

/// Throws InputError listing case_errors() when there is any.
void refuse_impossible_case(const io::CaseOptions& options);

} // namespace shockfrac::run
