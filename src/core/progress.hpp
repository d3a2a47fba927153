// Progress of a long run: a live line on a terminal, plain periodic lines otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace shockfrac::core {

class Progress {
public:
  enum class Mode { automatic, terminal, plain, quiet };
  /// `end` in the simulation's time unit (s); writes to `out` (stderr by default).
  /// `label` starts every line ("shot 2/5").
  Progress(double end, Mode mode = Mode::automatic, std::FILE* out = stderr,
           std::string label = "");

  /// A restarted run: its rate and ETA count from simulated time t and step `steps` (the
  /// checkpoint's), not from 0.
  void resume_from(double t, long steps) { t0_ = t, steps0_ = steps; }
  /// Reports simulated time t after `steps` steps (rate-limited internally).
  void update(double t, long steps);
  /// Final line.
  void finish(double t, long steps);

  /// "12 s", "3 min 20 s", "1 h 05 min".
  static std::string format_duration(double seconds);
  /// "250 steps/s", "2.5 steps/s", "3.12 s/step" (big runs).
  static std::string format_rate(long steps, double wall_seconds);

private:
  std::string line(double t, long steps) const;
  double elapsed() const;

  double end_;
  std::string label_;
  Mode mode_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
  double last_report_ = -1e30;
  double t0_ = 0.0; // where this process started (resume_from)
  long steps0_ = 0;
};

} // namespace shockfrac::core
