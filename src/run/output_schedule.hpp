// When to write: periodic and listed times up to the end, reached exactly by shortening a step.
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
  const std::vector<double>& times() const { return times_; }

private:
  std::vector<double> times_;
  std::size_t next_ = 0;
};

/// Tolerance for "t has reached a scheduled time": relative to the end time.
constexpr double schedule_tolerance = 1e-9;

} // namespace shockfrac::run
