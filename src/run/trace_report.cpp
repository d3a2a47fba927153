// trace_report: the traces a case reads, with their onset and trimmed baseline.
#include "run/trace_report.hpp"

#include "waveform/interpolant.hpp"
#include "waveform/onset.hpp"
#include "waveform/waveform.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <utility>

namespace shockfrac::run {
namespace {

// Untrimmed leading span, as a fraction of the trace's, above which a baseline is suspected.
constexpr double suspected_baseline_fraction = 0.02;
// Spline excursion beyond the samples' range, as a fraction of that range, that is reported.
constexpr double reported_overshoot_fraction = 0.02;

struct Overshoot {
  double amount = 0.0, time = 0.0; // beyond the samples' range (Pa), where (s)
};

/// The largest excursion of the interpolant beyond [min p, max p] of the samples, looked for at
/// 16 points per sample interval: a cubic spline rings after a front sampled too coarsely.
Overshoot spline_overshoot(const waveform::TraceSamples& s, waveform::Interpolation kind) {
  const waveform::Interpolant f(s.t, s.p, kind);
  const auto [lo, hi] = std::minmax_element(s.p.begin(), s.p.end());
  Overshoot worst;
  for (std::size_t i = 0; i + 1 < s.t.size(); ++i)
    for (int k = 1; k < 16; ++k) {
      const double t = s.t[i] + (s.t[i + 1] - s.t[i]) * k / 16.0;
      const double p = f(t);
      const double beyond = std::max(p - *hi, *lo - p);
      if (beyond > worst.amount) worst = {beyond, t};
    }
  return worst;
}

std::vector<std::pair<std::string, const waveform::WaveformSpec*>>
traces(const io::CaseOptions& c) {
  std::vector<std::pair<std::string, const waveform::WaveformSpec*>> list;
  if (c.shock && !c.shock->waveform.trace.empty())
    list.emplace_back("shock.waveform", &c.shock->waveform);
  if (c.solid && c.load.type == io::LoadType::surface_pressure && !c.load.waveform.trace.empty())
    list.emplace_back("solid.load.waveform", &c.load.waveform);
  return list;
}

} // namespace

std::vector<std::string> trace_report(const io::CaseOptions& c) {
  std::vector<std::string> lines;
  for (const auto& [key, spec] : traces(c)) {
    const waveform::LoadedTrace trace = waveform::load_trace(*spec);
    const auto& s = trace.samples;
    const double peak = *std::max_element(s.p.begin(), s.p.end());
    std::string line =
        fmt::format("{}.trace '{}': {} samples over {:.4g} us, peak {:.4g} MPa, ", key, spec->trace,
                    s.t.size(), (s.t.back() - s.t.front()) * 1e6, peak * 1e-6);
    line += trace.onset ? waveform::describe(*trace.onset)
                        : "t = 0 at the first sample (no onset given)";
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> trace_warnings(const io::CaseOptions& c) {
  std::vector<std::string> warnings;
  for (const auto& [key, spec] : traces(c)) {
    const waveform::LoadedTrace trace = waveform::load_trace(*spec);
    const auto& s = trace.samples;
    if (spec->interpolation == waveform::Interpolation::spline) {
      const auto [lo, hi] = std::minmax_element(s.p.begin(), s.p.end());
      const Overshoot o = spline_overshoot(s, spec->interpolation);
      if (o.amount > reported_overshoot_fraction * (*hi - *lo))
        warnings.push_back(fmt::format(
            "{}.trace '{}': the spline through the samples overshoots their range by {:.3g} MPa "
            "({:.1f} % of it) at t = {:.4g} us (a front sampled too coarsely rings); set "
            "{}.interpolation: linear to follow the samples",
            key, spec->trace, o.amount * 1e-6, 100.0 * o.amount / (*hi - *lo), o.time * 1e6, key));
    }
    if (spec->onset_auto || spec->onset_time) continue;
    const waveform::TraceOnset found = waveform::find_onset(s);
    if (found.baseline > suspected_baseline_fraction * (s.t.back() - s.t.front()))
      warnings.push_back(fmt::format(
          "{}.trace '{}' rises {:.4g} us after its first sample: t = 0 is its first sample, "
          "so this baseline delays the wave and enters fits; set {}.onset: auto to trim it (or "
          "onset: {:.6g} us to keep it and silence this warning)",
          key, spec->trace, found.baseline * 1e6, key, s.t.front() * 1e6));
  }
  return warnings;
}

} // namespace shockfrac::run
