// Line probes (issue 2): n points from `from` to `to`, sampled on a schedule, written as
// probes/NAME.csv with columns t,x,y,z,<fields> in SI (axisymmetric r is y), a row per point and
// time.
#pragma once

#include "io/case_options.hpp"
#include "run/output_schedule.hpp"
#include "run/physics_model.hpp"

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace shockfrac::run {

class ProbeRecorder {
public:
  ProbeRecorder(const io::ProbeOptions& options, double end);

  const std::string& name() const { return options_.name; }
  /// Next time this probe wants a sample after t.
  double next_after(double t) const { return schedule_.next_after(t); }
  /// Samples `model` if a sample is due at its current time.
  void record_if_due(const PhysicsModel& model) {
    std::vector<ProbeRecorder*> one{this};
    record_due(one, model);
  }
  /// The recorders with a sample due at the model's time sample it together: one call of
  /// PhysicsModel::probes (one collective on several ranks) for all of them.
  static void record_due(std::span<ProbeRecorder* const> recorders, const PhysicsModel& model);
  /// Rewrites probes/NAME.csv (atomically) with everything recorded so far.
  void write(const std::filesystem::path& probes_dir) const;
  const std::vector<std::array<double, 3>>& points() const { return points_; }
  std::size_t rows() const { return rows_.size() / columns(); }
  /// Checkpoint (physics.md 6.6): the rows so far; restoring at time t skips the samples up to t.
  const std::vector<double>& values() const { return rows_; }
  void restore(std::vector<double> rows, double t) {
    rows_ = std::move(rows);
    schedule_.skip_through(t);
  }

private:
  std::size_t columns() const { return 4 + options_.fields.size(); }

  io::ProbeOptions options_;
  OutputSchedule schedule_;
  std::vector<std::array<double, 3>> points_;
  std::vector<double> rows_; // row-major: t, x, y, z, fields...
};

} // namespace shockfrac::run
