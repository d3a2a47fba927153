// Checkpoint of the solid (physics.md 6.6): SolidModel and NonlocalAverage state into an archive.
#include "solid/solid_model_impl.hpp"

#include <fmt/format.h>

namespace shockfrac::solid {

void NonlocalAverage::save_state(core::StateArchive& a, const std::string& prefix) const {
  a.put(prefix + ".live", live_);
  a.put(prefix + ".neighbour", neighbour_);
  a.put(prefix + ".weight", weight_);
  a.put(prefix + ".total", total_);
  a.put(prefix + ".reach_max", reach_max_);
  a.put_value<std::uint64_t>(prefix + ".threads", thread_max_.size());
  for (std::size_t t = 0; t < thread_max_.size(); ++t)
    a.put(fmt::format("{}.thread_max.{}", prefix, t), thread_max_[t]);
}

void NonlocalAverage::restore_state(const core::StateArchive& a, const std::string& prefix) {
  a.get(prefix + ".live", live_);
  a.get(prefix + ".neighbour", neighbour_);
  a.get(prefix + ".weight", weight_);
  a.get(prefix + ".total", total_);
  a.get(prefix + ".reach_max", reach_max_);
  thread_max_.resize(a.value<std::uint64_t>(prefix + ".threads"));
  for (std::size_t t = 0; t < thread_max_.size(); ++t)
    a.get(fmt::format("{}.thread_max.{}", prefix, t), thread_max_[t]);
}

void SolidModel::save_state(core::StateArchive& a, const std::string& prefix) const {
  const Impl& m = *impl_;
  const std::string p = prefix + ".";
  a.put(p + "states", m.states);
  a.put(p + "sigma1_sum", m.sigma1_sum);
  a.put(p + "sigma_bar", m.sigma_bar);
  a.put_value(p + "window_passes", m.window_passes);
  a.put_value(p + "window_dt", m.window_dt);
  a.put_value(p + "pending_dt", m.pending_dt);
  if (m.nonlocal) m.nonlocal->save_state(a, p + "nonlocal");
  a.put(p + "mass", m.mass);
  a.put(p + "inv_mass", m.inv_mass);
  a.put(p + "intact", m.intact);
  a.put(p + "u", m.u);
  a.put(p + "v", m.v);
  a.put(p + "fext", m.fext);
  a.put_value<std::uint64_t>(p + "threads", m.fint.size());
  for (std::size_t t = 0; t < m.fint.size(); ++t) a.put(fmt::format("{}fint.{}", p, t), m.fint[t]);
  a.put(p + "surface", m.surface);
  a.put(p + "pressure", m.pressure);
  a.put_value<std::uint8_t>(p + "uniform.present", m.uniform.has_value());
  if (m.uniform) {
    a.put_text(p + "uniform.faces", m.uniform->first);
    a.put_value(p + "uniform.p", m.uniform->second);
  }
  a.put_value(p + "time", m.time);
  a.put_value(p + "dt_prev", m.dt_prev);
  a.put_value(p + "dt_last", m.dt_last);
  a.put_value<std::uint64_t>(p + "steps", m.steps);
  a.put_value(p + "strain_energy", m.strain_energy);
  a.put_value(p + "current", m.current);
  a.put_value(p + "peak", m.peak);
  a.put_optional(p + "peak_before_fracture", m.peak_before_fracture);
  a.put(p + "events", m.events);
  a.put_value<std::uint64_t>(p + "inherited_removed", m.inherited_removed);
  a.put_optional(p + "critical_zone", m.critical_zone);
  a.put_value(p + "ledger", m.ledger);
  a.put(p + "stiffness_k", m.stiffness_k);
  a.put(p + "viscous_q", m.viscous_q);
}

void SolidModel::restore_state(const core::StateArchive& a, const std::string& prefix) {
  Impl& m = *impl_;
  const std::string p = prefix + ".";
  const std::size_t elements = m.states.size(), dofs = m.u.size();
  a.get(p + "states", m.states);
  a.get(p + "u", m.u);
  if (m.states.size() != elements || m.u.size() != dofs)
    throw InputError(fmt::format("checkpoint: the solid state has {} elements and {} dofs, the "
                                 "mesh {} and {}",
                                 m.states.size(), m.u.size(), elements, dofs));
  a.get(p + "sigma1_sum", m.sigma1_sum);
  a.get(p + "sigma_bar", m.sigma_bar);
  a.get_value(p + "window_passes", m.window_passes);
  a.get_value(p + "window_dt", m.window_dt);
  a.get_value(p + "pending_dt", m.pending_dt);
  if (m.nonlocal) m.nonlocal->restore_state(a, p + "nonlocal");
  a.get(p + "mass", m.mass);
  a.get(p + "inv_mass", m.inv_mass);
  a.get(p + "intact", m.intact);
  a.get(p + "v", m.v);
  a.get(p + "fext", m.fext);
  m.fint.resize(a.value<std::uint64_t>(p + "threads"));
  for (std::size_t t = 0; t < m.fint.size(); ++t) a.get(fmt::format("{}fint.{}", p, t), m.fint[t]);
  m.scratch.assign(m.fint.size(), Impl::ThreadScratch{});
  a.get(p + "surface", m.surface);
  a.get(p + "pressure", m.pressure);
  m.uniform.reset();
  if (a.value<std::uint8_t>(p + "uniform.present"))
    m.uniform = {a.text(p + "uniform.faces"), a.value<double>(p + "uniform.p")};
  a.get_value(p + "time", m.time);
  a.get_value(p + "dt_prev", m.dt_prev);
  a.get_value(p + "dt_last", m.dt_last);
  m.steps = a.value<std::uint64_t>(p + "steps");
  a.get_value(p + "strain_energy", m.strain_energy);
  a.get_value(p + "current", m.current);
  a.get_value(p + "peak", m.peak);
  a.get_optional(p + "peak_before_fracture", m.peak_before_fracture);
  a.get(p + "events", m.events);
  m.inherited_removed = a.value<std::uint64_t>(p + "inherited_removed");
  a.get_optional(p + "critical_zone", m.critical_zone);
  a.get_value(p + "ledger", m.ledger);
  a.get(p + "stiffness_k", m.stiffness_k);
  a.get(p + "viscous_q", m.viscous_q);
}

} // namespace shockfrac::solid
