// Checkpoint of the solid (physics.md 6.6): SolidModel and NonlocalAverage state into an archive,
// each part listed once (visit_state) for both directions.
#include "solid/solid_model_impl.hpp"

#include <fmt/format.h>
#include <omp.h>

namespace shockfrac::solid {

template <class Io, class Self>
void NonlocalAverage::visit_state(Io& io, Self& self) {
  io.field("live", self.live_);
  io.field("neighbour", self.neighbour_);
  io.field("weight", self.weight_);
  io.field("total", self.total_);
  io.field("reach_max", self.reach_max_);
  io.field("thread_max", self.thread_max_);
}

namespace {

/// Everything of SolidModel::Impl that evolves; `m` is const when saving.
template <class Io, class Impl>
void visit_solid_state(Io& io, Impl& m) {
  io.field("states", m.states);
  io.field("u", m.u);
  io.field("sigma1_sum", m.sigma1_sum);
  io.field("sigma_bar", m.sigma_bar);
  io.field("window_passes", m.window_passes);
  io.field("window_dt", m.window_dt);
  io.field("pending_dt", m.pending_dt);
  if (m.nonlocal) {
    auto nested = io.nested("nonlocal");
    NonlocalAverage::visit_state(nested, *m.nonlocal);
  }
  io.field("mass", m.mass);
  io.field("inv_mass", m.inv_mass);
  io.field("intact", m.intact);
  io.field("v", m.v);
  io.field("fext", m.fext);
  io.field("fint", m.fint);
  io.field("surface", m.surface);
  io.field("pressure", m.pressure);
  std::uint8_t uniform = m.uniform.has_value();
  std::string faces = uniform ? m.uniform->first : std::string();
  double uniform_p = uniform ? m.uniform->second : 0.0;
  io.field("uniform.present", uniform);
  if (uniform) {
    io.field("uniform.faces", faces);
    io.field("uniform.p", uniform_p);
  }
  if constexpr (Io::loading) {
    m.uniform.reset();
    if (uniform) m.uniform.emplace(faces, uniform_p);
  }
  io.field("time", m.time);
  io.field("dt_prev", m.dt_prev);
  io.field("dt_last", m.dt_last);
  io.field("steps", m.steps);
  io.field("strain_energy", m.strain_energy);
  io.field("current", m.current);
  io.field("peak", m.peak);
  io.field("peak_before_fracture", m.peak_before_fracture);
  io.field("events", m.events);
  io.field("inherited_removed", m.inherited_removed);
  io.field("critical_zone", m.critical_zone);
  io.field("ledger", m.ledger);
  io.field("stiffness_k", m.stiffness_k);
  io.field("viscous_q", m.viscous_q);
}

} // namespace

void SolidModel::save_state(core::StateArchive& a, const std::string& prefix) const {
  core::StateSaver io(a, prefix);
  visit_solid_state(io, std::as_const(*impl_));
}

void SolidModel::restore_state(const core::StateArchive& a, const std::string& prefix) {
  Impl& m = *impl_;
  const std::size_t elements = m.states.size(), dofs = m.u.size();
  core::StateLoader io(a, prefix);
  visit_solid_state(io, m);
  if (m.states.size() != elements || m.u.size() != dofs)
    throw InputError(fmt::format("checkpoint: the solid state has {} elements and {} dofs, the "
                                 "mesh {} and {}",
                                 m.states.size(), m.u.size(), elements, dofs));
  m.index_surface(); // the restored surface
  m.scratch.clear(); // a checkpoint may hold one force buffer per thread: summed into one
  m.set_threads(omp_get_max_threads());
}

} // namespace shockfrac::solid
