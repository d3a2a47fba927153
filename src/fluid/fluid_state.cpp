// Checkpoint of the fluid (physics.md 6.6): FluidSolver and FvOperator state into an archive,
// each part listed once (visit_state) for both directions.
#include "fluid/fluid_solver.hpp"
#include "fluid/fv_operator.hpp"

#include <fmt/format.h>
#include <string>

namespace shockfrac::fluid {

template <class Io, class Self>
void FvOperator::visit_state(Io& io, Self& self) {
  // Between steps only the current primitives are alive (the other buffer is the next stage's
  // output); checkpoints of before 2026-12-18 hold both and load the same way.
  io.field("current", self.cur_);
  io.field(self.cur_ ? "w1" : "w0", self.w_[std::size_t(self.cur_)]);
  io.field("find_first", self.find_first_);
}

template <class Io, class Self>
void FluidSolver::visit_state(Io& io, Self& self) {
  const std::size_t cells = self.grid_.storage_cells();
  // The Runge-Kutta stage and accumulator arrays are rewritten by every step's first stage before
  // they are read: not saved (they keep the sizes the constructor gave them).
  io.field("u0", self.u0_);
  io.field("active", self.active_);
  if constexpr (Io::loading) {
    if (self.u0_[0].size() != cells || self.active_.size() != cells)
      throw InputError(fmt::format("checkpoint: the fluid state has {} cells, the grid {}",
                                   self.u0_[0].size(), cells));
    self.op_.set_active(self.active_);
  }
  io.field("cavitation", self.cavitation_);
  io.field("time", self.time_);
  io.field("prepared", self.prepared_);
  std::uint8_t has_residual = 0; // a field of older versions: no residual array any more
  io.field("has_residual", has_residual);
  auto op = io.nested("operator");
  FvOperator::visit_state(op, self.op_);
}

void FluidSolver::save_state(core::StateArchive& a, const std::string& prefix) const {
  core::StateSaver io(a, prefix);
  visit_state(io, *this);
}

void FluidSolver::restore_state(const core::StateArchive& a, const std::string& prefix) {
  core::StateLoader io(a, prefix);
  visit_state(io, *this);
}

} // namespace shockfrac::fluid
