// When to write: periodic and listed times up to the end, reached exactly by equal steps.
#pragma once

#include <vector>

namespace shockfrac::run {

class OutputSchedule {
public:
  /// Times every `every` (0: none) from 0, plus `at`, within [0, end]; sorted, unique.
  OutputSchedule(double every, const std::vector<double>& at, double end, bool include_end);

  /// The next scheduled time strictly after t (a huge value when none is left).
  double next_after(double t) const;
  /// True (once per time) when t has reached the next pending time.
  bool due(double t);
  /// Marks every time up to t as done, as due(t) does (a restart at t, physics.md 6.6).
  void skip_through(double t) { (void)due(t); }
  const std::vector<double>& times() const { return times_; }

private:
  std::vector<double> times_;
  std::size_t next_ = 0;
};

/// Tolerance for "t has reached a scheduled time": relative to the end time.
constexpr double schedule_tolerance = 1e-9;

/// The step (s) from t towards `next_event`: the gap split into the fewest equal steps not
/// longer than dt_max (up to a relative 1e-13). Equal steps, not a shortened last one: the
/// explicit solid's central difference is not stable under a step that changes periodically
/// (every output interval), even when each step is below the stable one.
double step_to_event(double t, double dt_max, double next_event);

} // namespace shockfrac::run
