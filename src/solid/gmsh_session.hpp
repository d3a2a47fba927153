// Internal: the Gmsh API is a process-wide singleton. A session serialises its use, initialises it
// silently (no config files, no terminal output) and finalises it on scope exit, even on throw.
// Gmsh sets the OpenMP thread count to its General.NumThreads: the session restores the
// caller's count on exit.
#pragma once

#include <mutex>
#include <string>

namespace shockfrac::solid::detail {

class GmshSession {
public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  /// The last error Gmsh logged (empty if none).
  static std::string last_error();

private:
  std::unique_lock<std::mutex> lock_;
  int omp_threads_ = 1;
};

} // namespace shockfrac::solid::detail
