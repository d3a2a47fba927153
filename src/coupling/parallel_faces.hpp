// A loop over the interface's faces on the OpenMP threads that throws as the serial loop would.
#pragma once

#include <cstddef>
#include <exception>

namespace shockfrac::coupling {

/// Runs body(k) for k in [0, n), on the OpenMP threads when `parallel`. An exception thrown by
/// body is rethrown after the loop: the one of the smallest k, the one a serial loop meets first.
template <class Body>
void for_each_face(std::ptrdiff_t n, bool parallel, Body&& body) {
  std::ptrdiff_t failed = n;
  std::exception_ptr error;
#pragma omp parallel for if (parallel) schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    try {
      body(k);
    } catch (...) {
#pragma omp critical(for_each_face_error)
      if (k < failed) failed = k, error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

} // namespace shockfrac::coupling
