// Coupled runs: fluid and solid advanced by the staggered FIVER integrator (physics.md 3.5)
// behind the driver's PhysicsModel interface; outputs reuse the fluid and solid helpers.
#pragma once

#include "coupling/staggered.hpp"
#include "diagnostics/fluid_balance.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/case_options.hpp"
#include "run/coupled_solid_ranks.hpp"
#include "run/coupling_ranks.hpp"
#include "run/fluid_model.hpp"
#include "run/physics_model.hpp"
#include "solid/solid_model.hpp"
#include "waveform/features.hpp"
#include "waveform/waveform.hpp"

#include <optional>
#include <utility>

namespace shockfrac::run {

class CoupledModel : public PhysicsModel {
public:
  /// `carried`: the damage of the previous shot (physics.md 6.4), or null.
  explicit CoupledModel(const io::CaseOptions& options,
                        const solid::DamageHistory* carried = nullptr);

  double time() const override { return integrator_.time(); }
  double stable_dt() const override;
  void advance(double dt) override;
  std::vector<std::string> history_columns() const override;
  std::vector<double> history_values() const override;
  double probe(std::string_view field, const std::array<double, 3>& x) const override;
  std::vector<double> probes(std::span<const ProbeSample> samples) const override;
  std::vector<WrittenField> write_fields(const std::filesystem::path& dir,
                                         int index) const override;
  void summarize(nlohmann::json& summary) const override;
  void save_state(core::StateArchive& archive) const override;
  void restore_state(const core::StateArchive& archive) override;
  /// design.md 6: on several ranks each rank steps its piece of the solid (partitioned) or the
  /// whole solid (replicated: rank 0's file holds it); model_state.cpp.
  SolidLayout solid_layout() const override;
  double fluid_cell_stages() const override { return cell_stages_; }
  double solid_element_steps() const override { return element_steps_; }
  TimeShares time_shares() const override;
  std::vector<Notice> take_notices() override { return std::exchange(notices_, {}); }
  std::optional<solid::DamageHistory> damage_history() const override;

private:
  void watch_cavitation(bool hit_before);
  /// On several ranks, in a catch block: MPI_Abort with this rank's error.
  [[noreturn]] void stop_every_rank() const;
  /// A distributed run's halo (its communicator and boxes), or null on one rank.
  const FluidHalo* halo() const { return ranks_.halo.get(); }
  /// The sum over the ranks (the value itself on one rank).
  double rank_sum(double x) const { return halo() ? halo()->comm().sum(x) : x; }
  /// Whether the solid is partitioned over the ranks (design.md 6; else whole on every rank).
  bool partitioned() const { return solid_.distributed != nullptr; }

  io::CaseOptions options_;
  std::optional<waveform::Waveform> incident_;         // the shock block's pulse, if any
  std::optional<waveform::WaveformFeatures> features_; // its peak, trough and rise
  // design.md 6: on several ranks, each holds a box of the fluid and a piece of the solid
  // (parallel.solid: partitioned) or the whole solid (replicated).
  FluidRanks ranks_;
  std::unique_ptr<CouplingRanks> exchange_; // the coupling's messages (null on one rank)
  fluid::FluidSolver fluid_;
  CoupledSolid solid_;
  coupling::StaggeredIntegrator integrator_;
  double cell_stages_ = 0, element_steps_ = 0;
  long steps_ = 0;
  // The stone counts as hit once a Gauss point's gauge load exceeds hit_load_ (Pa): 1 % of the
  // incident peak (without an incident wave: 1 % of p_ambient - p_min).
  double hit_load_ = 0, hit_time_ = -1;
  bool clip_noticed_ = false;
  std::vector<Notice> notices_;
  // The fluid's energy balance (physics.md 6.2): initial energies, far-field outflow so far and
  // its current rate.
  diagnostics::FluidEnergy fluid_initial_, outflow_rate_, outflow_{};
};

} // namespace shockfrac::run
