// Checkpoint of the fluid (physics.md 6.6): FluidSolver and FvOperator state into an archive.
#include "fluid/fluid_solver.hpp"
#include "fluid/fv_operator.hpp"

#include <fmt/format.h>

namespace shockfrac::fluid {
namespace {

void put_fields(core::StateArchive& a, const std::string& name, const Fields& f) {
  for (std::size_t q = 0; q < f.size(); ++q) a.put(fmt::format("{}.{}", name, q), f[q]);
}

void get_fields(const core::StateArchive& a, const std::string& name, Fields& f) {
  for (std::size_t q = 0; q < f.size(); ++q) a.get(fmt::format("{}.{}", name, q), f[q]);
}

} // namespace

void FvOperator::save_state(core::StateArchive& a, const std::string& prefix) const {
  put_fields(a, prefix + ".w0", w_[0]);
  put_fields(a, prefix + ".w1", w_[1]);
  a.put_value(prefix + ".current", cur_);
  a.put_value<std::uint8_t>(prefix + ".find_first", find_first_);
}

void FvOperator::restore_state(const core::StateArchive& a, const std::string& prefix) {
  get_fields(a, prefix + ".w0", w_[0]);
  get_fields(a, prefix + ".w1", w_[1]);
  a.get_value(prefix + ".current", cur_);
  find_first_ = a.value<std::uint8_t>(prefix + ".find_first") != 0;
}

void FluidSolver::save_state(core::StateArchive& a, const std::string& prefix) const {
  put_fields(a, prefix + ".u0", u0_);
  put_fields(a, prefix + ".stage", stage_);
  put_fields(a, prefix + ".acc", acc_);
  a.put(prefix + ".active", active_);
  a.put_value(prefix + ".cavitation", cavitation_);
  a.put_value(prefix + ".time", time_);
  a.put_value<std::uint8_t>(prefix + ".prepared", prepared_);
  a.put_value<std::uint8_t>(prefix + ".has_residual", !residual_[0].empty()); // memory_mb
  op_.save_state(a, prefix + ".operator");
}

void FluidSolver::restore_state(const core::StateArchive& a, const std::string& prefix) {
  const std::size_t cells = grid_.storage_cells();
  get_fields(a, prefix + ".u0", u0_);
  get_fields(a, prefix + ".stage", stage_);
  get_fields(a, prefix + ".acc", acc_);
  a.get(prefix + ".active", active_);
  if (u0_[0].size() != cells || active_.size() != cells)
    throw InputError(
        fmt::format("checkpoint: the fluid state has {} cells, the grid {}", u0_[0].size(), cells));
  op_.set_active(active_);
  a.get_value(prefix + ".cavitation", cavitation_);
  a.get_value(prefix + ".time", time_);
  prepared_ = a.value<std::uint8_t>(prefix + ".prepared") != 0;
  if (a.value<std::uint8_t>(prefix + ".has_residual") && residual_[0].size() != cells)
    residual_ = make_fields(cells); // overwritten by every stage before it is read
  op_.restore_state(a, prefix + ".operator");
}

} // namespace shockfrac::fluid
