// From an exception that ended a command to its message on stderr and its exit code
// (core/exit_codes.hpp, docs/user-guide.md 7).
#pragma once

#include <exception>
#include <string>

namespace shockfrac::core {

struct ErrorReport {
  int code = 0;
  std::string kind; // "error", "interrupted" or "internal error" (a bug)
  std::string message;
};

/// The exit code and message of an exception (std::filesystem and iostream failures and
/// bad_alloc count as I/O and memory errors, not internal ones).
ErrorReport describe_error(std::exception_ptr error);

/// Prints `shockfrac: KIND: MESSAGE` on stderr and returns the exit code.
int report_error(std::exception_ptr error);

} // namespace shockfrac::core
