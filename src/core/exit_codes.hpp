// The program's exit codes (docs/user-guide.md 7): what a script or a study can tell apart.
#pragma once

namespace shockfrac::exit_code {

inline constexpr int ok = 0;
inline constexpr int input_error = 1;    // bad case, --set value, trace or command line
inline constexpr int internal_error = 2; // a bug, or memory exhausted despite the preflight
inline constexpr int io_error = 3;       // a file or folder the machine could not read or write
inline constexpr int numerical_stop = 4; // the run went non-finite (summary status: failed)
/// 128 + the signal: 130 for SIGINT, 143 for SIGTERM (summary status: interrupted).
inline constexpr int interrupted(int signal) {
  return 128 + signal;
}

} // namespace shockfrac::exit_code
