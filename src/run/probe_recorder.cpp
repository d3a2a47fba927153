// ProbeRecorder: sampling and CSV output of line probes.
#include "run/probe_recorder.hpp"

#include "io/atomic_file.hpp"

#include <fmt/format.h>
#include <ostream>

namespace shockfrac::run {

ProbeRecorder::ProbeRecorder(const io::ProbeOptions& options, double end)
    : options_(options), schedule_(options.every, options.at, end, false) {
  for (int i = 0; i < options_.n; ++i) {
    const double s = options_.n == 1 ? 0.0 : static_cast<double>(i) / (options_.n - 1);
    std::array<double, 3> x{0, 0, 0};
    for (std::size_t d = 0; d < options_.from.size(); ++d)
      x[d] = options_.from[d] + s * (options_.to[d] - options_.from[d]);
    points_.push_back(x);
  }
}

void ProbeRecorder::record_due(std::span<ProbeRecorder* const> recorders,
                               const PhysicsModel& model) {
  const double t = model.time();
  std::vector<ProbeRecorder*> due;
  std::vector<ProbeSample> samples;
  for (ProbeRecorder* r : recorders) {
    if (!r->schedule_.due(t)) continue;
    due.push_back(r);
    for (const auto& x : r->points_)
      for (const auto& field : r->options_.fields) samples.push_back({field, x});
  }
  if (due.empty()) return;
  const std::vector<double> values = model.probes(samples);
  std::size_t next = 0;
  for (ProbeRecorder* r : due)
    for (const auto& x : r->points_) {
      r->rows_.insert(r->rows_.end(), {t, x[0], x[1], x[2]});
      for (std::size_t f = 0; f < r->options_.fields.size(); ++f)
        r->rows_.push_back(values[next++]);
    }
}

void ProbeRecorder::write(const std::filesystem::path& probes_dir) const {
  io::write_atomically(probes_dir / (options_.name + ".csv"), [&](std::ostream& out) {
    out << "t,x,y,z";
    for (const auto& f : options_.fields) out << ',' << f;
    out << '\n';
    const std::size_t n = columns();
    for (std::size_t r = 0; r < rows_.size(); r += n) {
      for (std::size_t c = 0; c < n; ++c)
        out << (c ? "," : "") << fmt::format("{:.10g}", rows_[r + c]);
      out << '\n';
    }
  });
}

} // namespace shockfrac::run
