// Checkpoint of the coupling (physics.md 6.6): intersector, FIVER flux counters and the staggered
// integrator's lagged state into an archive, each part listed once (visit_state) for both
// directions.
#include "coupling/intersector.hpp"
#include "coupling/solver_adapters.hpp"
#include "coupling/staggered.hpp"

#include <type_traits>

namespace shockfrac::coupling {

template <class Io, class Self>
void Intersector::visit_state(Io& io, Self& self) {
  const std::size_t storage = self.active_.size();
  io.field("active", self.active_);
  if (self.active_.size() != storage)
    throw InputError("checkpoint: the intersector's flags do not match the fluid grid");
  io.field("edges", self.edges_);
  io.field("faces", self.faces_);
  io.field("swept", self.swept_);
  io.field("x_search", self.x_search_);
  io.field("faces_at_search", self.faces_at_search_);
  io.field("inactive", self.inactive_);
  io.field("closed", self.closed_);
  io.field("unmatched", self.unmatched_);
  io.field("borrowed", self.borrowed_);
  io.field("searches", self.searches_);
  if constexpr (std::is_same_v<Io, core::StateLoader>) self.mark_corners();
}

template <class Io, class Self>
void FiverFluxes::visit_state(Io& io, Self& self) {
  io.field("faces_done", self.faces_done_);
  io.field("star_clips", self.star_clips_);
}

template <class Io, class Self>
void StaggeredIntegrator::visit_state(Io& io, Self& self) {
  io.field("p_now", self.p_now_);
  io.field("v_mid_prev", self.v_mid_prev_);
  io.field("v_half_prev", self.v_half_prev_);
  io.field("z_now", self.z_now_);
  io.field("q_now", self.q_now_);
  io.field("q_prev", self.q_prev_);
  io.field("ds_last", self.ds_last_);
  io.field("ds_before", self.ds_before_);
  io.field("dt_prev", self.dt_prev_);
  io.field("have_prev", self.have_prev_);
  io.field("substeps", self.substeps_);
  io.field("solid_steps", self.solid_steps_);
  io.field("times", self.times_);
  auto intersector = io.nested("intersector");
  Intersector::visit_state(intersector, *self.x_);
  auto fluxes = io.nested("fluxes");
  FiverFluxes::visit_state(fluxes, *self.fluxes_);
}

void StaggeredIntegrator::save_state(core::StateArchive& a, const std::string& prefix) const {
  core::StateSaver io(a, prefix);
  visit_state(io, *this);
}

void StaggeredIntegrator::restore_state(const core::StateArchive& a, const std::string& prefix) {
  core::StateLoader io(a, prefix);
  visit_state(io, *this);
  surface_version_ = ~std::uint64_t(0); // rebuilt from the restored solid at its next use
}

} // namespace shockfrac::coupling
