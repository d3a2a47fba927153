// pack_owned_state and assign_gathered_state (partition_output.hpp).
#include "solid/partition_output.hpp"

#include "solid/solid_model_impl.hpp"

#include <algorithm>

namespace shockfrac::solid {

std::vector<double> pack_owned_state(const PartitionedSolid& piece) {
  const auto& m = PartitionAccess::of(piece.model());
  const LocalPart& part = piece.part();
  std::vector<double> out;
  std::size_t owned_nodes = 0, owned_elements = 0;
  for (const auto o : part.owned_node) owned_nodes += o;
  for (const auto o : part.owned_element) owned_elements += o;
  out.push_back(double(owned_nodes));
  for (std::size_t n = 0; n < part.node_global.size(); ++n) {
    if (!part.owned_node[n]) continue;
    out.push_back(part.node_global[n]);
    for (const auto* field : {&m.u, &m.v, &m.fint, &m.fext, &m.inv_mass})
      for (int c = 0; c < m.nc; ++c) out.push_back((*field)[n * m.nc + c]);
    out.push_back(m.mass[n]);
    out.push_back(m.intact[n]);
  }
  out.push_back(double(owned_elements));
  for (std::size_t e = 0; e < part.element_global.size(); ++e) {
    if (!part.owned_element[e]) continue;
    const auto& st = m.states[e];
    out.insert(out.end(),
               {double(part.element_global[e]), st.D, st.eroded ? 1.0 : 0.0, st.eroded_time,
                st.release, m.stiffness_k.empty() ? 1.0 : m.stiffness_k[e]});
  }
  std::vector<const ErosionEvent*> owned;
  for (const auto& ev : m.events)
    if (part.owned_element[ev.element]) owned.push_back(&ev);
  out.push_back(double(owned.size()));
  for (const auto* ev : owned)
    out.insert(out.end(),
               {ev->time, double(part.element_global[ev->element]), ev->position[0],
                ev->position[1], ev->position[2], ev->mass_removed, ev->momentum_removed[0],
                ev->momentum_removed[1], ev->momentum_removed[2]});
  return out;
}

void assign_gathered_state(SolidModel& global, std::span<const double> pieces,
                           const ReducedDiagnostics& r, const PartitionedSolid& piece) {
  auto& g = PartitionAccess::of(global);
  const auto& p = PartitionAccess::of(piece.model());
  const int nc = g.nc;
  g.events.clear();
  std::size_t k = 0;
  while (k < pieces.size()) {
    const auto nodes = std::size_t(pieces[k++]);
    for (std::size_t i = 0; i < nodes; ++i) {
      const auto n = std::size_t(pieces[k++]);
      for (auto* field : {&g.u, &g.v, &g.fint, &g.fext, &g.inv_mass})
        for (int c = 0; c < nc; ++c) (*field)[n * nc + c] = pieces[k++];
      g.mass[n] = pieces[k++];
      g.intact[n] = std::uint32_t(pieces[k++]);
    }
    const auto elements = std::size_t(pieces[k++]);
    for (std::size_t i = 0; i < elements; ++i) {
      const auto e = std::size_t(pieces[k++]);
      auto& st = g.states[e];
      st.D = pieces[k++];
      st.eroded = pieces[k++] != 0.0;
      st.eroded_time = pieces[k++];
      st.release = pieces[k++];
      const double stiffness = pieces[k++];
      if (!g.stiffness_k.empty()) g.stiffness_k[e] = stiffness;
    }
    const auto events = std::size_t(pieces[k++]);
    for (std::size_t i = 0; i < events; ++i, k += 9) {
      ErosionEvent ev;
      ev.time = pieces[k];
      ev.element = std::uint32_t(pieces[k + 1]);
      ev.position = {pieces[k + 2], pieces[k + 3], pieces[k + 4]};
      ev.mass_removed = pieces[k + 5];
      ev.momentum_removed = {pieces[k + 6], pieces[k + 7], pieces[k + 8]};
      g.events.push_back(ev);
    }
  }
  // The serial order: by step, then element.
  std::sort(g.events.begin(), g.events.end(), [](const ErosionEvent& a, const ErosionEvent& b) {
    return a.time < b.time || (a.time == b.time && a.element < b.element);
  });
  g.time = p.time;
  g.steps = p.steps;
  g.dt_prev = p.dt_prev;
  g.dt_last = p.dt_last;
  using S = PartitionShares;
  const auto& s = r.sums;
  auto& L = g.ledger;
  L.work = s[S::work], L.work_ahead = s[S::work_ahead], L.kinetic = s[S::kinetic];
  L.strain = s[S::strain], L.damage = s[S::damage], L.eroded = s[S::eroded];
  L.viscous = s[S::viscous], L.damage_new = s[S::damage_new], L.eroded_new = s[S::eroded_new];
  L.viscous_new = s[S::viscous_new], L.initial = s[S::initial];
  L.work_max = r.work_max;
  L.residual_max = r.residual_max;
  g.strain_energy = s[S::strain_now];
  g.current = r.current;
  g.peak = r.peak;
  g.peak_before_fracture = r.peak_before_fracture;
  g.critical_zone = r.critical_zone;
  g.uniform = p.uniform;
  const std::vector<double> fext = g.fext;
  g.rebuild_surface(); // the wetted surface of the gathered states, loaded as on the ranks
  g.fext = fext;
}

} // namespace shockfrac::solid
