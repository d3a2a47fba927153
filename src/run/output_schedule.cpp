// OutputSchedule: merged periodic and listed output times.
#include "run/output_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shockfrac::run {

OutputSchedule::OutputSchedule(double every, const std::vector<double>& at, double end,
                               bool include_end) {
  const double tol = schedule_tolerance * end;
  if (every > 0)
    for (long k = 0; k * every <= end + tol; ++k) times_.push_back(std::min(k * every, end));
  for (double t : at)
    if (t >= 0 && t <= end + tol) times_.push_back(std::min(t, end));
  if (include_end) times_.push_back(end);
  std::sort(times_.begin(), times_.end());
  times_.erase(
      std::unique(times_.begin(), times_.end(), [tol](double a, double b) { return b - a <= tol; }),
      times_.end());
}

double OutputSchedule::next_after(double t) const {
  for (std::size_t i = next_; i < times_.size(); ++i)
    if (times_[i] > t * (1 + schedule_tolerance) + 1e-300) return times_[i];
  return std::numeric_limits<double>::max();
}

double step_to_event(double t, double dt_max, double next_event) {
  const double gap = next_event - t;
  if (!(gap > 0.0) || !(dt_max > 0.0) || gap <= dt_max) return std::min(gap, dt_max);
  double n = std::ceil(gap / dt_max);
  if (n > 1.0 && gap / (n - 1.0) <= dt_max * (1.0 + 1e-13)) n -= 1.0;
  return gap / n;
}

bool OutputSchedule::due(double t) {
  if (next_ >= times_.size()) return false;
  const double tol = schedule_tolerance * std::max(std::abs(times_.back()), 1e-300);
  if (t + tol < times_[next_]) return false;
  while (next_ < times_.size() && times_[next_] <= t + tol) ++next_;
  return true;
}

} // namespace shockfrac::run
