// trace_report: the traces a case reads, with their onset and trimmed baseline.
#include "run/trace_report.hpp"

#include "waveform/onset.hpp"
#include "waveform/waveform.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <utility>

namespace shockfrac::run {
namespace {

// Untrimmed leading span, as a fraction of the trace's, above which a baseline is suspected.
constexpr double suspected_baseline_fraction = 0.02;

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
    if (spec->onset_auto || spec->onset_time) continue;
    const waveform::LoadedTrace trace = waveform::load_trace(*spec);
    const auto& s = trace.samples;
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
