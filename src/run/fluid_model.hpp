// Fluid-only runs: the FluidSolver behind the driver's PhysicsModel interface, and the fluid
// output helpers (probes, VTK snapshots, summary block) that coupled runs reuse.
#pragma once

#include "fluid/fluid_solver.hpp"
#include "io/case_options.hpp"
#include "run/physics_model.hpp"

#include <utility>

namespace shockfrac::run {

/// A fluid probe field (rho, u, v, w, p) at x; NaN for a solid field or a point inside the body.
double fluid_probe(const fluid::FluidSolver& solver, std::string_view field,
                   const std::array<double, 3>& x);

/// Writes fields/fluid_NNNN.vtr (rho, p, velocity, active; only those in `only` unless it is
/// empty: output.fields) for snapshot `index`.
WrittenField write_fluid_fields(const fluid::FluidSolver& solver, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only = {});

/// History columns and values of the fluid: total mass and energy (full domain), max |p - p0|, max
/// |V|.
std::vector<std::string> fluid_history_columns();
std::vector<double> fluid_history_values(const fluid::FluidSolver& solver);

/// The summary's "fluid" block: cells, active cells, memory, the cavitation cut-off's tally.
nlohmann::json fluid_summary(const fluid::FluidSolver& solver);

/// The log line of the run's first cavitation clip (physics.md 6.3) once it has happened, else
/// empty; `context` says whether it was in the free field before a body was hit.
std::string first_clip_text(const fluid::FluidSolver& solver, std::string_view context);

class FluidModel : public PhysicsModel {
public:
  explicit FluidModel(const io::CaseOptions& options);

  double time() const override { return solver_.time(); }
  double stable_dt() const override { return solver_.stable_dt(); }
  void advance(double dt) override;
  std::vector<std::string> history_columns() const override { return fluid_history_columns(); }
  std::vector<double> history_values() const override { return fluid_history_values(solver_); }
  double probe(std::string_view field, const std::array<double, 3>& x) const override {
    return fluid_probe(solver_, field, x);
  }
  std::vector<WrittenField> write_fields(const std::filesystem::path& dir,
                                         int index) const override {
    return {write_fluid_fields(solver_, dir, index, vtk_fields_)};
  }
  void summarize(nlohmann::json& summary) const override;
  void save_state(core::StateArchive& archive) const override;
  void restore_state(const core::StateArchive& archive) override;
  double fluid_cell_stages() const override { return cell_stages_; }
  TimeShares time_shares() const override { return {fluid_seconds_, 0, 0, 0}; }
  std::vector<Notice> take_notices() override { return std::exchange(notices_, {}); }

private:
  fluid::FluidSolver solver_;
  std::vector<std::string> vtk_fields_; // output.fields
  double cell_stages_ = 0, fluid_seconds_ = 0, last_dt_ = 0, min_dt_ = 0;
  bool clip_noticed_ = false;
  std::vector<Notice> notices_;
};

} // namespace shockfrac::run
