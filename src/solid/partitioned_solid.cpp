// PartitionedSolid: the serial model on a rank's piece, stepped in halves (partitioned_solid.hpp).
#include "solid/partitioned_solid.hpp"

#include "core/error.hpp"
#include "solid/solid_model_impl.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <omp.h>

namespace shockfrac::solid {

PieceInputs piece_inputs(const SolidModel& global, const ElementPartition& p, int rank) {
  return piece_inputs(global, p, rank, index_parts(global.mesh(), p));
}

PieceInputs piece_inputs(const SolidModel& global, const ElementPartition& p, int rank,
                         const PartIndex& index) {
  const auto& g = PartitionAccess::of(global);
  PieceInputs in{make_local_part(global.mesh(), p, rank, index),
                 g.critical_dt,
                 g.h_min,
                 g.viscous_xi,
                 g.strength_min,
                 g.window_length,
                 {},
                 {}};
  if (!g.strength.empty())
    for (const auto e : in.part.element_global) in.strength.push_back(g.strength[e]);
  // A later shot of a sequence (physics.md 6.4): the piece's share of the body's damage_history(),
  // from its own elements only (a piece without damage inherits nothing, as from zeros).
  const auto& held = in.part.element_global;
  if (std::any_of(held.begin(), held.end(),
                  [&](std::uint32_t e) { return g.states[e].D > 0 || g.removed(e); }))
    for (const auto e : held) {
      in.inherited.D.push_back(g.states[e].D);
      in.inherited.removed.push_back(g.removed(e));
    }
  return in;
}

PartitionedSolid::PartitionedSolid(const SolidModel& global, const ElementPartition& p, int rank)
    : PartitionedSolid(piece_inputs(global, p, rank), global.options()) {}

PartitionedSolid::PartitionedSolid(PieceInputs in, const SolidOptions& options)
    : part_(std::move(in.part)), model_(part_.mesh, options) {
  auto& m = PartitionAccess::of(model_);
  // The whole body's stable step, bulk-viscosity bound, nonlocal window and strengths.
  m.critical_dt = in.critical_dt;
  m.h_min = in.h_min;
  m.viscous_xi = in.viscous_xi;
  m.window_length = in.window_length;
  if (!in.strength.empty()) {
    if (in.strength.size() != m.strength.size())
      throw Error(fmt::format("solid piece: {} strengths for {} elements", in.strength.size(),
                              m.strength.size()));
    m.strength = std::move(in.strength);
    m.strength_min = in.strength_min;
  }
  if (!in.inherited.D.empty()) model_.inherit_damage(in.inherited);
  m.counted = part_.owned_element;
  m.element_pass(0.0); // the initial level again, its energies over the owned elements
  m.peak = m.current;
  for (std::size_t n = 0; n < part_.node_global.size(); ++n)
    if (part_.owned_node[n])
      for (int c = 0; c < m.nc; ++c) owned_dofs_.push_back(std::uint32_t(n * m.nc + c));
  force_.resize(owned_dofs_.size());
}

void PartitionedSolid::advance_nodes(double dt) {
  auto& m = PartitionAccess::of(model_);
  if (!(dt > 0.0) || dt > model_.stable_dt() * (1.0 + 1e-12))
    throw InputError(fmt::format("solid: time step {:.6g} s refused: the stable step is {:.6g} s",
                                 dt, model_.stable_dt()));
  if (static_cast<int>(m.scratch.size()) != omp_get_max_threads())
    m.set_threads(omp_get_max_threads());
  // physics.md 6.2 over the owned dofs: f_ext . v^(n-1/2), then f_ext . v^(n+1/2), v M v, F . v.
  double ev0 = 0.0, ev1 = 0.0, mvv = 0.0, fv = 0.0;
  for (std::size_t i = 0; i < owned_dofs_.size(); ++i) {
    const auto d = owned_dofs_[i];
    force_[i] = m.fext[d] - m.fint[d];
    ev0 += m.fext[d] * m.v[d];
  }
  const auto ledger = m.ledger;
  m.node_pass(dt, 0.5 * (m.dt_prev + dt));
  for (std::size_t i = 0; i < owned_dofs_.size(); ++i) {
    const auto d = owned_dofs_[i];
    ev1 += m.fext[d] * m.v[d];
    fv += force_[i] * m.v[d];
    mvv += m.inv_mass[d] > 0.0 ? m.v[d] * m.v[d] / m.inv_mass[d] : 0.0;
  }
  m.ledger.work = ledger.work + ledger.work_ahead + 0.5 * m.dt_prev * ev0;
  m.ledger.work_ahead = 0.5 * dt * ev1;
  m.ledger.kinetic = 0.5 * mvv - 0.5 * dt * fv;
}

StepReport PartitionedSolid::advance_elements(double dt) {
  auto& m = PartitionAccess::of(model_);
  events_before_ = m.events.size();
  const StepReport report = m.advance_elements(dt);
  m.close_ledger(); // the initial level of this rank's share; the maxima are the caller's
  eroded_step_ = 0;
  for (std::size_t i = events_before_; i < m.events.size(); ++i)
    eroded_step_ += part_.owned_element[m.events[i].element];
  return report;
}

std::vector<double> PartitionedSolid::pack_nodes(std::span<const std::uint32_t> nodes) const {
  const auto& m = PartitionAccess::of(model_);
  std::vector<double> out;
  out.reserve(nodes.size() * 2 * m.nc);
  for (const auto n : nodes)
    for (int c = 0; c < m.nc; ++c)
      out.push_back(m.u[n * m.nc + c]), out.push_back(m.v[n * m.nc + c]);
  return out;
}

void PartitionedSolid::unpack_nodes(std::span<const std::uint32_t> nodes,
                                    std::span<const double> values) {
  auto& m = PartitionAccess::of(model_);
  std::size_t k = 0;
  for (const auto n : nodes)
    for (int c = 0; c < m.nc; ++c) m.u[n * m.nc + c] = values[k++], m.v[n * m.nc + c] = values[k++];
}

namespace {
constexpr int element_values = 5; // D, eroded, eroded_time, release, sigma_bar
}

std::vector<double> PartitionedSolid::pack_elements(std::span<const std::uint32_t> elements) const {
  const auto& m = PartitionAccess::of(model_);
  std::vector<double> out;
  out.reserve(elements.size() * element_values);
  for (const auto e : elements) {
    const auto& st = m.states[e];
    out.insert(out.end(), {st.D, st.eroded ? 1.0 : 0.0, st.eroded_time, st.release,
                           m.sigma_bar.empty() ? 0.0 : m.sigma_bar[e]});
  }
  return out;
}

void PartitionedSolid::unpack_elements(std::span<const std::uint32_t> elements,
                                       std::span<const double> values) {
  auto& m = PartitionAccess::of(model_);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto e = elements[i];
    const double* x = values.data() + i * element_values;
    auto& st = m.states[e];
    if (st.eroded != (x[1] != 0.0))
      throw NumericalError(fmt::format("solid partition: ghost element {} is {} on its owner but "
                                       "not on rank {} at t = {:.6g} s",
                                       part_.element_global[e], st.eroded ? "intact" : "eroded",
                                       part_.rank, m.time));
    st.D = x[0];
    st.eroded_time = x[2];
    st.release = x[3];
    if (!m.sigma_bar.empty()) m.sigma_bar[e] = x[4];
  }
}

void PartitionedSolid::assign_wetted_surface(std::span<const SurfaceFace> whole) {
  auto& m = PartitionAccess::of(model_);
  const auto& held = part_.element_global;
  std::vector<SurfaceFace> faces;
  std::uint32_t next_gauss = 0;
  for (const SurfaceFace& f : whole) {
    const auto it = std::lower_bound(held.begin(), held.end(), f.element);
    if (it == held.end() || *it != f.element) continue;
    faces.push_back(make_face(m.mesh, std::uint32_t(it - held.begin()), f.local, f.tag));
    faces.back().first_gauss = next_gauss;
    next_gauss += faces.back().n_gauss;
  }
  m.set_surface(std::move(faces));
}

PartitionShares PartitionedSolid::shares() const {
  const auto& m = PartitionAccess::of(model_);
  const auto& L = m.ledger;
  PartitionShares s;
  s.sums = {L.work,    L.work_ahead,    L.kinetic,           L.strain,     L.damage,
            L.eroded,  L.viscous,       L.damage_new,        L.eroded_new, L.viscous_new,
            L.initial, m.strain_energy, double(eroded_step_)};
  s.sigma1_max = m.current.value;
  s.sigma1_element = part_.element_global[m.current.element];
  return s;
}

CriticalZone PartitionedSolid::critical_zone_share() const {
  const auto& m = PartitionAccess::of(model_);
  CriticalZone z;
  const double d_near = CriticalZone::fraction * m.options.damage.D_c;
  for (std::size_t e = 0; e < m.states.size(); ++e) {
    if (!part_.owned_element[e] || m.states[e].D < d_near) continue;
    const Vec3 c = m.centroid(e);
    for (int k = 0; k < 3; ++k) {
      z.min[k] = z.elements ? std::min(z.min[k], c[k]) : c[k];
      z.max[k] = z.elements ? std::max(z.max[k], c[k]) : c[k];
    }
    ++z.elements;
  }
  return z;
}

std::array<double, 3> PartitionedSolid::history_shares() const {
  const auto& m = PartitionAccess::of(model_);
  double ke = 0.0, dv = 0.0, v = 0.0;
  for (const auto d : owned_dofs_) ke += m.dof_kinetic_energy(d);
  for (std::size_t e = 0; e < m.states.size(); ++e) { // diagnostics::damage_average's sums
    if (!part_.owned_element[e]) continue;
    dv += m.states[e].D * model_.element_volume(e);
    v += model_.element_volume(e);
  }
  return {ke, dv, v};
}

} // namespace shockfrac::solid
