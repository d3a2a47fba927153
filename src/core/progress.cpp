// Progress lines: simulated time, steps, rate and ETA.
#include "core/progress.hpp"

#include <cmath>
#include <fmt/format.h>
#include <unistd.h>

namespace shockfrac::core {

Progress::Progress(double end, Mode mode, std::FILE* out, std::string label)
    : end_(end), label_(label.empty() ? label : label + ": "), mode_(mode), out_(out),
      start_(std::chrono::steady_clock::now()) {
  if (mode_ == Mode::automatic) mode_ = isatty(fileno(out_)) ? Mode::terminal : Mode::plain;
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::format_duration(double s) {
  if (s < 60) return fmt::format("{:.0f} s", s);
  if (s < 3600) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60));
  return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::fmod(s, 3600) / 60);
}

std::string Progress::format_rate(long steps, double wall) {
  const double per_second = wall > 0 ? steps / wall : 0.0;
  if (per_second >= 10 || per_second == 0) return fmt::format("{:.0f} steps/s", per_second);
  if (per_second >= 1) return fmt::format("{:.1f} steps/s", per_second);
  return fmt::format("{:.3g} s/step", 1 / per_second); // big runs: seconds per step
}

std::string Progress::line(double t, long steps) const {
  const double wall = elapsed();
  const double fraction = end_ > 0 ? t / end_ : 1.0;
  const double done = end_ > t0_ ? (t - t0_) / (end_ - t0_) : 1.0; // of this process's share
  std::string eta = done > 1e-6 ? format_duration(wall * (1 - done) / done) : "?";
  return label_ +
         fmt::format("t = {:.4g} us / {:.4g} us ({:3.0f} %), step {}, {}, elapsed {}, ETA {}",
                     t * 1e6, end_ * 1e6, 100 * fraction, steps, format_rate(steps - steps0_, wall),
                     format_duration(wall), eta);
}

void Progress::update(double t, long steps) {
  if (mode_ == Mode::quiet) return;
  const double wall = elapsed();
  const double interval = mode_ == Mode::terminal ? 0.2 : 10.0;
  if (wall - last_report_ < interval) return;
  last_report_ = wall;
  if (mode_ == Mode::terminal)
    fmt::print(out_, "\r{}\x1b[K", line(t, steps));
  else
    fmt::print(out_, "{}\n", line(t, steps));
  std::fflush(out_);
}

void Progress::finish(double t, long steps) {
  if (mode_ == Mode::quiet) return;
  fmt::print(out_, "{}{}\n", mode_ == Mode::terminal ? "\r" : "", line(t, steps));
  std::fflush(out_);
}

} // namespace shockfrac::core
