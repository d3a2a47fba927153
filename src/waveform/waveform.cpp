// Waveform sources and modifiers, and make_waveform (physics.md 2.3).
#include "waveform/waveform.hpp"

#include "core/error.hpp"
#include "waveform/presets.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::waveform {
namespace {

void positive(double v, std::string_view key, std::string_view what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(fmt::format("waveform.{}: expected a positive {}, got {:g}", key, what, v));
}

std::vector<double> sorted_unique(std::vector<double> v, double lo, double hi) {
  std::erase_if(v, [&](double x) { return !(x >= lo && x <= hi); });
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

} // namespace

Waveform Waveform::model(const Eq22Params& params, double duration, double p_max) {
  validate(params);
  positive(duration, "duration", "time");
  positive(p_max, "p_max", "pressure");
  Waveform w;
  w.params_ = params;
  w.K_ = eq22_K(params);
  w.p_max_ = p_max;
  w.duration_ = duration;
  const double tr = eq22_rise_time_bar(params) * duration;
  std::vector<double> points{0.0, tr, 4.0 * tr, 20.0 * tr, duration};
  if (const double z = eq22_zero_crossing_bar(params); z > 0.0 && z < 1.0) {
    w.zero_crossing_ = z * duration;
    points.push_back(z * duration);
  }
  w.breakpoints_ = sorted_unique(std::move(points), 0.0, duration);
  return w;
}

Waveform Waveform::trace(const TraceSamples& samples, Interpolation interpolation) {
  const auto& t = samples.t;
  const auto& p = samples.p;
  if (t.size() != p.size() || t.size() < 2)
    throw InputError(
        fmt::format("waveform.trace: expected at least 2 (time, pressure) samples, got {}",
                    std::min(t.size(), p.size())));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(p[i]))
      throw InputError(fmt::format("waveform.trace: sample {} is not finite", i + 1));
    if (i > 0 && !(t[i] > t[i - 1]))
      throw InputError(fmt::format("waveform.trace: time of sample {} does not increase", i + 1));
  }
  Waveform w;
  std::vector<double> shifted(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) shifted[i] = t[i] - t.front();
  w.duration_ = shifted.back();
  if (!std::isfinite(w.duration_))
    throw InputError(
        fmt::format("waveform.trace: the span {} s to {} s is out of range", t.front(), t.back()));
  const auto peak = std::max_element(p.begin(), p.end());
  w.p_max_ = *peak;
  w.interpolant_.emplace(shifted, p, interpolation);
  // First downward crossing after the largest sample: bracket between samples, then bisect.
  for (auto i = static_cast<std::size_t>(peak - p.begin()) + 1; i < p.size(); ++i) {
    if (p[i] >= 0.0) continue;
    double lo = shifted[i - 1], hi = shifted[i];
    for (int it = 0; it < 100 && hi - lo > 1e-15 * w.duration_; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((*w.interpolant_)(mid) >= 0.0 ? lo : hi) = mid;
    }
    w.zero_crossing_ = 0.5 * (lo + hi);
    break;
  }
  std::vector<double> points = shifted;
  if (w.zero_crossing_) points.push_back(*w.zero_crossing_);
  w.breakpoints_ = sorted_unique(std::move(points), 0.0, w.duration_);
  return w;
}

Waveform Waveform::scaled(double factor) const {
  positive(factor, "scale", "factor");
  Waveform w = *this;
  w.scale_ *= factor;
  return w;
}

Waveform Waveform::truncated_tensile() const {
  Waveform w = *this;
  w.truncated_ = true;
  return w;
}

double Waveform::base_pressure(double t) const {
  if (params_) return p_max_ * eq22_pbar(*params_, K_, t / duration_);
  return (*interpolant_)(t);
}

double Waveform::pressure(double t) const {
  if (!(t >= 0.0 && t <= duration_) || (!params_ && !interpolant_)) return 0.0;
  const double p = scale_ * base_pressure(t);
  if (truncated_ && zero_crossing_ && t >= *zero_crossing_) return std::max(p, 0.0);
  return p;
}

LoadedTrace load_trace(const WaveformSpec& spec) {
  LoadedTrace loaded{read_trace_csv(spec.trace, {spec.trace_time_unit, spec.trace_pressure_unit}),
                     std::nullopt};
  try {
    if (spec.onset_auto)
      loaded.onset = find_onset(loaded.samples);
    else if (spec.onset_time)
      loaded.onset = onset_at(loaded.samples, *spec.onset_time);
  } catch (const InputError& e) {
    throw InputError(fmt::format("trace '{}': {}", spec.trace, e.what()));
  }
  if (loaded.onset) loaded.samples = trim_to_onset(loaded.samples, *loaded.onset);
  return loaded;
}

Waveform make_waveform(const WaveformSpec& spec) {
  if (!spec.preset.empty() && !spec.trace.empty())
    throw InputError(
        fmt::format("waveform: give either a preset ('{}') or a trace ('{}'), not both",
                    spec.preset, spec.trace));
  Waveform w = [&] {
    if (!spec.trace.empty()) return Waveform::trace(load_trace(spec).samples, spec.interpolation);
    WaveformSpec base = spec;
    base.scale = 1.0; // the spec's own scale is applied below, once
    if (!spec.preset.empty()) {
      const auto p = preset_spec(spec.preset);
      if (!p) {
        std::string known;
        for (const auto& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
        throw InputError(
            fmt::format("waveform.preset: unknown preset '{}' (known: {})", spec.preset, known));
      }
      base = *p;
    }
    Waveform m = Waveform::model({base.alpha, base.beta, base.t1}, base.duration, base.p_max);
    return base.scale == 1.0 ? m : m.scaled(base.scale);
  }();
  if (spec.scale != 1.0) w = w.scaled(spec.scale);
  if (spec.truncate_tensile) w = w.truncated_tensile();
  return w;
}

} // namespace shockfrac::waveform
