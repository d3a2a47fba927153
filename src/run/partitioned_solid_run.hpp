// Solid-only runs on several ranks (design.md 6): the partitioned solid (distributed_solid.hpp)
// loaded by the case's prescribed pressure: a snapshot piece per rank, history from the
// reductions, probes and summary from the state gathered on rank 0.
#pragma once

#include "io/case_options.hpp"
#include "par/communicator.hpp"
#include "run/physics_model.hpp"
#include "solid/solid_model.hpp"
#include "solid/solid_options.hpp"
#include "waveform/waveform.hpp"

#include <memory>

namespace shockfrac::run {

/// The partition radius of a case's solid: the nonlocal length when nonlocal damage is on, else
/// 0 (physics.md 6.1).
double ghost_radius(const solid::SolidOptions& options);

/// The whole body of a case on rank 0 of `comm` (null elsewhere: the ranks receive their pieces,
/// distributed_solid.hpp), with the damage `carried` from the previous shot when given (rank 0's:
/// the other ranks pass null); a failure to build it stops every rank with its message.
std::unique_ptr<solid::SolidModel> whole_solid_on_root(const io::CaseOptions& options,
                                                       const solid::DamageHistory* carried,
                                                       const par::Communicator& comm);

/// `check --ranks`: the solid's partition over `ranks` (method, owned elements and ghosts per
/// rank).
std::string solid_partition_report(const io::CaseOptions& options, int ranks);

class DistributedSolid;

class PartitionedSolidRun : public PhysicsModel {
public:
  /// `carried`: the previous shot's damage (physics.md 6.4) on rank 0, null elsewhere and in a
  /// first shot.
  explicit PartitionedSolidRun(const io::CaseOptions& options,
                               const solid::DamageHistory* carried = nullptr);
  ~PartitionedSolidRun() override;

  double time() const override;
  double stable_dt() const override;
  void advance(double dt) override;
  std::vector<std::string> history_columns() const override;
  std::vector<double> history_values() const override;
  double probe(std::string_view field, const std::array<double, 3>& x) const override;
  std::vector<WrittenField> write_fields(const std::filesystem::path& dir,
                                         int index) const override;
  void summarize(nlohmann::json& summary) const override;
  /// Checkpoint (physics.md 6.6): this rank's piece and the reduced diagnostics (model_state.cpp).
  void save_state(core::StateArchive& archive) const override;
  void restore_state(const core::StateArchive& archive) override;
  SolidLayout solid_layout() const override;
  /// Rank 0's gathered body's (collective; null elsewhere).
  std::optional<solid::DamageHistory> damage_history() const override;
  double solid_element_steps() const override { return element_steps_; }
  TimeShares time_shares() const override { return {0, solid_seconds_, 0, 0}; }

private:
  std::unique_ptr<DistributedSolid> solid_;
  waveform::Waveform load_;
  std::string faces_;
  std::vector<std::string> vtk_fields_;
  double element_steps_ = 0, solid_seconds_ = 0;
};

} // namespace shockfrac::run
