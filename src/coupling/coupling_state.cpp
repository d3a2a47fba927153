// Checkpoint of the coupling (physics.md 6.6): intersector, FIVER flux counters and the staggered
// integrator's lagged state into an archive.
#include "coupling/intersector.hpp"
#include "coupling/solver_adapters.hpp"
#include "coupling/staggered.hpp"

namespace shockfrac::coupling {

void Intersector::save_state(core::StateArchive& a, const std::string& prefix) const {
  const std::string p = prefix + ".";
  a.put(p + "active", active_);
  a.put(p + "edges", edges_);
  a.put(p + "faces", faces_);
  a.put(p + "swept", swept_);
  a.put(p + "x_search", x_search_);
  const std::uint64_t counts[] = {faces_at_search_, inactive_, closed_,
                                  unmatched_,       borrowed_, std::uint64_t(searches_)};
  a.put(p + "counts", std::span<const std::uint64_t>(counts));
}

void Intersector::restore_state(const core::StateArchive& a, const std::string& prefix) {
  const std::string p = prefix + ".";
  const std::size_t storage = active_.size();
  a.get(p + "active", active_);
  if (active_.size() != storage)
    throw InputError("checkpoint: the intersector's flags do not match the fluid grid");
  a.get(p + "edges", edges_);
  a.get(p + "faces", faces_);
  a.get(p + "swept", swept_);
  a.get(p + "x_search", x_search_);
  std::vector<std::uint64_t> c;
  a.get(p + "counts", c);
  if (c.size() != 6) throw InputError("checkpoint: the intersector's counters are incomplete");
  faces_at_search_ = c[0], inactive_ = c[1], closed_ = c[2], unmatched_ = c[3], borrowed_ = c[4];
  searches_ = int(c[5]);
}

void FiverFluxes::save_state(core::StateArchive& a, const std::string& prefix) const {
  a.put_value<std::uint64_t>(prefix + ".faces_done", faces_done_);
  a.put_value<std::uint64_t>(prefix + ".star_clips", star_clips_);
}

void FiverFluxes::restore_state(const core::StateArchive& a, const std::string& prefix) {
  faces_done_ = a.value<std::uint64_t>(prefix + ".faces_done");
  star_clips_ = a.value<std::uint64_t>(prefix + ".star_clips");
}

void StaggeredIntegrator::save_state(core::StateArchive& a, const std::string& prefix) const {
  const std::string p = prefix + ".";
  a.put(p + "p_now", p_now_);
  a.put(p + "v_mid_prev", v_mid_prev_);
  a.put(p + "v_half_prev", v_half_prev_);
  a.put(p + "z_now", z_now_);
  a.put(p + "q_now", q_now_);
  a.put(p + "q_prev", q_prev_);
  const double scalars[] = {ds_last_, ds_before_, dt_prev_};
  a.put(p + "scalars", std::span<const double>(scalars));
  a.put_value<std::uint8_t>(p + "have_prev", have_prev_);
  a.put_value(p + "substeps", substeps_);
  a.put_value<std::uint64_t>(p + "solid_steps", solid_steps_);
  a.put_value(p + "times", times_);
  x_->save_state(a, p + "intersector");
  fluxes_->save_state(a, p + "fluxes");
}

void StaggeredIntegrator::restore_state(const core::StateArchive& a, const std::string& prefix) {
  const std::string p = prefix + ".";
  a.get(p + "p_now", p_now_);
  a.get(p + "v_mid_prev", v_mid_prev_);
  a.get(p + "v_half_prev", v_half_prev_);
  a.get(p + "z_now", z_now_);
  a.get(p + "q_now", q_now_);
  a.get(p + "q_prev", q_prev_);
  std::vector<double> s;
  a.get(p + "scalars", s);
  if (s.size() != 3) throw InputError("checkpoint: the coupling's step sizes are incomplete");
  ds_last_ = s[0], ds_before_ = s[1], dt_prev_ = s[2];
  have_prev_ = a.value<std::uint8_t>(p + "have_prev") != 0;
  a.get_value(p + "substeps", substeps_);
  solid_steps_ = a.value<std::uint64_t>(p + "solid_steps");
  a.get_value(p + "times", times_);
  x_->restore_state(a, p + "intersector");
  fluxes_->restore_state(a, p + "fluxes");
}

} // namespace shockfrac::coupling
