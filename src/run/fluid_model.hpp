// Fluid-only runs: the FluidSolver behind the driver's PhysicsModel interface, and the fluid
// output helpers (probes, VTK snapshots, summary block) that coupled runs reuse.
#pragma once

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/case_options.hpp"
#include "run/fluid_halo.hpp"
#include "run/physics_model.hpp"

#include <memory>
#include <utility>

namespace shockfrac::run {

// The helpers below take a distributed run's `ranks` (null: one rank); they are then collective
// (every rank calls them in the same order) and return the whole grid's values on every rank.

/// The summary's time.dt_fluid: the stable step of the state reached, or null when a numerical
/// stop in a step's last stage left that state inadmissible (the summary is still written).
template <class StableDt>
nlohmann::json summary_dt(StableDt&& stable_dt) {
  try {
    return stable_dt();
  } catch (const NumericalError&) {
    return nullptr;
  }
}

/// A fluid probe field (rho, u, v, w, p) at x; NaN for a solid field or a point inside the body.
double fluid_probe(const fluid::FluidSolver& solver, std::string_view field,
                   const std::array<double, 3>& x, const FluidHalo* ranks = nullptr);

/// Many fluid probe values (as fluid_probe, in order); on several ranks the boxes' shares of
/// every sample are gathered in one collective and summed in rank order.
std::vector<double> fluid_probes(const fluid::FluidSolver& solver,
                                 std::span<const ProbeSample> samples,
                                 const FluidHalo* ranks = nullptr);

/// Writes fields/fluid_NNNN.vtr (rho, p, velocity, active; only those in `only` unless it is
/// empty: output.fields) for snapshot `index`; on several ranks each writes its piece
/// fluid_NNNN_rR.vtr and rank 0 the fluid_NNNN.pvtr that joins them.
WrittenField write_fluid_fields(const fluid::FluidSolver& solver, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only = {},
                                const FluidHalo* ranks = nullptr);

/// History columns and values of the fluid: total mass and energy (full domain), max |p - p0|, max
/// |V|.
std::vector<std::string> fluid_history_columns();
std::vector<double> fluid_history_values(const fluid::FluidSolver& solver,
                                         const FluidHalo* ranks = nullptr);

/// The summary's "fluid" block: cells, active cells, memory, the cavitation cut-off's tally.
nlohmann::json fluid_summary(const fluid::FluidSolver& solver, const FluidHalo* ranks = nullptr);

/// A distributed run's split of the fluid over par::Communicator::world(): this rank's box and
/// its halo exchange (null on one rank). InputError if the grid is too small for the ranks.
struct FluidRanks {
  fluid::GridBox box;
  std::unique_ptr<FluidHalo> halo;
};
FluidRanks distribute_fluid(const io::CaseOptions& options);

/// The cavitation cut-off's tally over the whole grid (physics.md 6.3): counts and energy summed,
/// the first clip the earliest rank's (the lowest rank among equals).
fluid::CavitationTally cavitation_tally(const fluid::FluidSolver& solver,
                                        const FluidHalo* ranks = nullptr);

/// The log line of the run's first cavitation clip (physics.md 6.3) once it has happened, else
/// empty; `context` says whether it was in the free field before a body was hit.
std::string first_clip_text(const fluid::FluidSolver& solver, std::string_view context,
                            const FluidHalo* ranks = nullptr);

class FluidModel : public PhysicsModel {
public:
  explicit FluidModel(const io::CaseOptions& options);

  double time() const override { return solver_.time(); }
  double stable_dt() const override;
  void advance(double dt) override;
  std::vector<std::string> history_columns() const override { return fluid_history_columns(); }
  std::vector<double> history_values() const override {
    return fluid_history_values(solver_, ranks_.halo.get());
  }
  double probe(std::string_view field, const std::array<double, 3>& x) const override {
    return fluid_probe(solver_, field, x, ranks_.halo.get());
  }
  std::vector<double> probes(std::span<const ProbeSample> samples) const override {
    return fluid_probes(solver_, samples, ranks_.halo.get());
  }
  std::vector<WrittenField> write_fields(const std::filesystem::path& dir,
                                         int index) const override {
    return {write_fluid_fields(solver_, dir, index, vtk_fields_, ranks_.halo.get())};
  }
  void summarize(nlohmann::json& summary) const override;
  void save_state(core::StateArchive& archive) const override;
  void restore_state(const core::StateArchive& archive) override;
  double fluid_cell_stages() const override { return cell_stages_; }
  TimeShares time_shares() const override { return {fluid_seconds_, 0, 0, 0}; }
  std::vector<Notice> take_notices() override { return std::exchange(notices_, {}); }

private:
  /// On several ranks, in a catch block: MPI_Abort with this rank's error.
  [[noreturn]] void stop_every_rank() const;

  FluidRanks ranks_;
  fluid::FluidSolver solver_;
  std::vector<std::string> vtk_fields_; // output.fields
  double cell_stages_ = 0, fluid_seconds_ = 0, last_dt_ = 0, min_dt_ = 0;
  bool clip_noticed_ = false;
  std::vector<Notice> notices_;
};

} // namespace shockfrac::run
