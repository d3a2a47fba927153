// What every fuzzed input must satisfy: refused with an InputError that names a key or a line, or
// loaded with finite values only; never another exception, never longer than 5 s of CPU time.
#pragma once

#include <functional>
#include <string>

namespace shockfrac::test {

/// CPU seconds an input may take to load or be refused.
constexpr double fuzz_time_limit = 5.0;

/// How one input ended: loaded, refused (with the message) or broken (why the test fails).
struct FuzzOutcome {
  enum class Kind { loaded, refused, broken } kind = Kind::loaded;
  std::string message;
  double seconds = 0.0;
};

/// Runs `load` (which throws to refuse): an InputError is `refused` when `located` accepts its
/// message, else `broken`; any other exception is `broken`.
FuzzOutcome fuzz_outcome(const std::function<void()>& load,
                         const std::function<bool(const std::string&)>& located);

/// Whether an error message locates the mistake: a file line ("case.yaml:12", "line 3"), a case
/// key path ("fluid.grid.h"), a --set assignment or a study key.
bool names_key_or_line(const std::string& message);

/// The first value of a resolved case (YAML with units) that is not finite, or "".
std::string non_finite_value(const std::string& resolved_yaml);

} // namespace shockfrac::test
