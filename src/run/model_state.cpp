// Checkpoint of the driver's models (physics.md 6.6): each saves its solvers and its own
// counters under "model.".
#include "run/coupled_model.hpp"
#include "run/coupled_solid_ranks.hpp"
#include "run/distributed_solid.hpp"
#include "run/fluid_model.hpp"
#include "run/partitioned_solid_run.hpp"
#include "run/solid_run.hpp"

#include <limits>

namespace shockfrac::run {
namespace {

/// The partitioned solid's reduced diagnostics, listed once for both directions.
template <class Io, class Reduced>
void visit_reduced(Io& io, Reduced& r) {
  io.field("sums", r.sums);
  io.field("work_max", r.work_max);
  io.field("residual_max", r.residual_max);
  io.field("current", r.current);
  io.field("peak", r.peak);
  io.field("peak_before_fracture", r.peak_before_fracture);
  io.field("critical_zone", r.critical_zone);
}

} // namespace

void FluidModel::save_state(core::StateArchive& a) const {
  solver_.save_state(a, "model.fluid");
  const double s[] = {cell_stages_, fluid_seconds_, last_dt_, min_dt_};
  a.put("model.counters", std::span<const double>(s));
  a.put_value<std::uint8_t>("model.clip_noticed", clip_noticed_);
}

void FluidModel::restore_state(const core::StateArchive& a) {
  solver_.restore_state(a, "model.fluid");
  std::vector<double> s;
  a.get("model.counters", s);
  if (s.size() != 4) throw InputError("checkpoint: the fluid model's counters are incomplete");
  cell_stages_ = s[0], fluid_seconds_ = s[1], last_dt_ = s[2], min_dt_ = s[3];
  clip_noticed_ = a.value<std::uint8_t>("model.clip_noticed") != 0;
}

void SolidRun::save_state(core::StateArchive& a) const {
  model_.save_state(a, "model.solid");
  const double s[] = {element_steps_, solid_seconds_};
  a.put("model.counters", std::span<const double>(s));
}

void SolidRun::restore_state(const core::StateArchive& a) {
  model_.restore_state(a, "model.solid");
  std::vector<double> s;
  a.get("model.counters", s);
  if (s.size() != 2) throw InputError("checkpoint: the solid model's counters are incomplete");
  element_steps_ = s[0], solid_seconds_ = s[1];
}

void DistributedSolid::save_state(core::StateArchive& a, const std::string& prefix) const {
  piece_->model().save_state(a, prefix); // this rank's piece, ghosts included
  const double s[] = {exchange_seconds_, double(eroded_), double(events_seen_)};
  a.put(prefix + ".distributed.counters", std::span<const double>(s));
  a.put(prefix + ".distributed.eroded_last", eroded_last_);
  core::StateSaver io(a, prefix + ".distributed.reduced");
  visit_reduced(io, reduced_);
}

void DistributedSolid::restore_state(const core::StateArchive& a, const std::string& prefix) {
  piece_->model().restore_state(a, prefix);
  std::vector<double> s;
  a.get(prefix + ".distributed.counters", s);
  if (s.size() != 3)
    throw InputError("checkpoint: the partitioned solid's counters are incomplete");
  exchange_seconds_ = s[0], eroded_ = std::size_t(s[1]), events_seen_ = std::size_t(s[2]);
  a.get(prefix + ".distributed.eroded_last", eroded_last_);
  core::StateLoader io(a, prefix + ".distributed.reduced");
  visit_reduced(io, reduced_);
  gathered_steps_ = std::size_t(-1); // rank 0's whole body from the restored pieces
}

SolidLayout PartitionedSolidRun::solid_layout() const {
  return {"partitioned", {}, solid_->partition_digest()};
}

void PartitionedSolidRun::save_state(core::StateArchive& a) const {
  solid_->save_state(a, "model.solid");
  const double s[] = {element_steps_, solid_seconds_};
  a.put("model.counters", std::span<const double>(s));
}

void PartitionedSolidRun::restore_state(const core::StateArchive& a) {
  solid_->restore_state(a, "model.solid");
  std::vector<double> s;
  a.get("model.counters", s);
  if (s.size() != 2)
    throw InputError("checkpoint: the partitioned solid run's counters are incomplete");
  element_steps_ = s[0], solid_seconds_ = s[1];
}

SolidLayout CoupledModel::solid_layout() const {
  if (!halo()) return {"whole", {}, {}};
  if (partitioned()) return {"partitioned", {}, solid_.distributed->partition_digest()};
  return {"replicated", {"model.solid."}, {}};
}

void CoupledModel::save_state(core::StateArchive& a) const {
  fluid_.save_state(a, "model.fluid");
  if (partitioned()) {
    solid_.distributed->save_state(a, "model.solid");
    solid_.ranks->save_state(a, "model.whole_body_eroded");
  } else
    solid_.whole->save_state(a, "model.solid");
  integrator_.save_state(a, "model.coupling");
  const double s[] = {cell_stages_,           element_steps_,          hit_time_,
                      fluid_initial_.total,   fluid_initial_.acoustic, outflow_rate_.total,
                      outflow_rate_.acoustic, outflow_.total,          outflow_.acoustic,
                      fluid_initial_.mass,    outflow_rate_.mass,      outflow_.mass};
  a.put("model.counters", std::span<const double>(s));
  a.put_value<std::uint8_t>("model.clip_noticed", clip_noticed_);
}

void CoupledModel::restore_state(const core::StateArchive& a) {
  fluid_.restore_state(a, "model.fluid");
  if (partitioned()) {
    solid_.distributed->restore_state(a, "model.solid");
    solid_.ranks->restore_state(a, "model.whole_body_eroded");
  } else
    solid_.whole->restore_state(a, "model.solid");
  integrator_.restore_state(a, "model.coupling");
  std::vector<double> s;
  a.get("model.counters", s);
  // 9 counters: a checkpoint of before the fluid balance's mass terms (their sums stay unknown).
  if (s.size() == 9) s.resize(12, std::numeric_limits<double>::quiet_NaN());
  if (s.size() != 12) throw InputError("checkpoint: the coupled model's counters are incomplete");
  cell_stages_ = s[0], element_steps_ = s[1], hit_time_ = s[2];
  fluid_initial_ = {s[3], s[4], s[9]};
  outflow_rate_ = {s[5], s[6], s[10]};
  outflow_ = {s[7], s[8], s[11]};
  clip_noticed_ = a.value<std::uint8_t>("model.clip_noticed") != 0;
}

} // namespace shockfrac::run
