// FluidSolver: options checks, initial state, CFL step, Runge-Kutta stages, probes and totals.
#include "fluid/fluid_solver.hpp"

#include "core/error.hpp"
#include "fluid/initial_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::fluid {
namespace {

const FluidOptions& validated(const FluidOptions& o) {
  validate(o);
  return o;
}

std::size_t bytes(const Fields& f) {
  std::size_t b = 0;
  for (const auto& v : f) b += v.capacity() * sizeof(double);
  return b;
}

} // namespace

double estimated_bytes_per_cell(const Grid& grid) {
  // U0, RK4 accumulator (or SSP stage), two primitive sets: 5 doubles each; active mask and
  // flags.
  const double per_storage = 4 * 5 * sizeof(double) + sizeof(double) + 1;
  return per_storage * double(grid.storage_cells()) / double(grid.interior_cells());
}

FluidSolver::FluidSolver(const FluidOptions& options,
                         std::optional<waveform::IncidentShock> incident, const GridBox& box,
                         HaloExchange* halo)
    : options_(validated(options)), grid_(options.geometry, options.grid, box),
      eos_(options.eos), ambient_{options.ambient.rho, 0.0, 0.0, 0.0, options.ambient.p},
      op_(grid_, eos_, options.scheme,
          resolve_sides(options.geometry, options.boundary, options.grid.symmetry), ambient_,
          options.cavitation),
      u0_(make_fields(grid_.storage_cells())),
      stage_(make_fields(options.scheme.integrator == Integrator::rk4 ? 0 : grid_.storage_cells())),
      acc_(make_fields(options.scheme.integrator == Integrator::rk4 ? grid_.storage_cells() : 0)),
      active_(grid_.storage_cells(), 1),
      incident_(options.initial.type == InitialType::incident_shock ? std::move(incident)
                                                                    : std::nullopt),
      halo_(halo) {
  op_.set_halo(halo);
  set_state([&](const std::array<double, 3>&) { return ambient_; });
  set_state(make_initial_state(options, incident_));
  op_.find_first_clip(options.cavitation.model == CavitationModel::cutoff);
  if (options.initial.type == InitialType::riemann) {
    // physics.md 3.1: the far field's outside state is the free field of the initial condition,
    // the left or right state (the ambient water would drain a high-pressure side).
    const auto& in = options.initial;
    const Primitive left{in.left.rho, in.left.u, 0.0, 0.0, in.left.p};
    const Primitive right{in.right.rho, in.right.u, 0.0, 0.0, in.right.p};
    op_.set_far_field([left, right, x0 = in.x0](const std::array<double, 3>& x) {
      return x[0] < x0 ? left : right;
    });
  }
}

int FluidSolver::stages_per_step() const {
  return options_.scheme.integrator == Integrator::rk4 ? 4 : 3;
}

void FluidSolver::set_state(const std::function<Primitive(const std::array<double, 3>&)>& f) {
  const IndexBox b = grid_.interior();
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        set_cell(c, f(grid_.centre(c)));
      }
}

void FluidSolver::set_cell(std::size_t cell, const Primitive& q) {
  if (!eos_.admissible(q.rho, q.p))
    throw NumericalError(fmt::format(
        "fluid initial state inadmissible at x = ({:.6g}, {:.6g}, {:.6g}) m: "
        "rho {} kg/m3, p {} Pa",
        grid_.centre(cell)[0], grid_.centre(cell)[1], grid_.centre(cell)[2], q.rho, q.p));
  const Conserved c = to_conserved(q, eos_);
  u0_[0][cell] = c.rho;
  u0_[1][cell] = c.mx;
  u0_[2][cell] = c.my;
  u0_[3][cell] = c.mz;
  u0_[4][cell] = c.E;
  prepared_ = false;
}

Primitive FluidSolver::cell_state(std::size_t c) const {
  return to_primitive({u0_[0][c], u0_[1][c], u0_[2][c], u0_[3][c], u0_[4][c]}, eos_);
}

double FluidSolver::stable_dt() const {
  const IndexBox b = grid_.interior();
  const int dims = grid_.dimensions();
  double rate = 0.0;
  bool bad = false;
#pragma omp parallel for if (grid_.parallel()) collapse(2) reduction(max : rate) reduction(|| : bad)
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (!active_[c]) continue;
        const Primitive q = cell_state(c);
        if (!eos_.admissible(q.rho, q.p)) {
          bad = true;
          continue;
        }
        const double cs = eos_.sound_speed(q.rho, q.p);
        const double v[3] = {q.u, q.v, q.w};
        const int s[3] = {i, j, k};
        double r = 0.0;
        for (int a = 0; a < dims; ++a) r += (std::abs(v[a]) + cs) / grid_.width(a, s[a]);
        rate = std::max(rate, r);
      }
  if (bad || !std::isfinite(rate))
    throw NumericalError(fmt::format("fluid state inadmissible at t = {} s (stable_dt)", time_));
  return options_.cfl / rate;
}

void FluidSolver::check_state(std::size_t bad, double t) const {
  if (bad == npos_cell) return;
  const auto x = grid_.centre(bad);
  const auto ijk = grid_.coordinates(bad);
  auto g = grid_.ghosts();
  for (int a = 0; a < 3; ++a) g[a] -= grid_.offset()[a]; // the cell's global index
  const Fields& w = op_.primitive();
  const double rho = w[0][bad], p = w[4][bad];
  std::string field;
  if (!std::isfinite(rho) || !std::isfinite(p) || !std::isfinite(w[1][bad]) ||
      !std::isfinite(w[2][bad]) || !std::isfinite(w[3][bad]))
    field = fmt::format("non-finite state (rho {}, u ({}, {}, {}), p {})", rho, w[1][bad],
                        w[2][bad], w[3][bad], p);
  else if (!(rho > 0.0))
    field = fmt::format("density rho = {} kg/m3 <= 0", rho);
  else
    field = fmt::format("pressure p = {} Pa with p + p_inf = {} Pa <= 0", p, p + eos_.p_inf);
  throw NumericalError(
      fmt::format("fluid: {} in cell ({}, {}, {}) at x = ({:.6g}, {:.6g}, {:.6g}) m, "
                  "t = {:.6g} s",
                  field, ijk[0] - g[0], ijk[1] - g[1], ijk[2] - g[2], x[0], x[1], x[2], t));
}

void FluidSolver::advance(double dt, InterfaceFluxes* hooks) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw NumericalError(fmt::format("fluid: time step {} s at t = {} s", dt, time_));
  // w: the share of the stage state's clip in the step's result (the product of the later
  // stages' b; RK4's intermediate states are not stored, their clips only shape residuals).
  struct Stage {
    StageKind kind;
    double a, b, d, e, t, w;
  };
  std::array<Stage, 4> stages{};
  const double t = time_;
  if (options_.scheme.integrator == Integrator::rk4) {
    stages = {Stage{StageKind::rk4_first, 0, 0, dt / 2, dt / 6, t, 0},
              Stage{StageKind::rk4_mid, 0, 0, dt / 2, dt / 3, t + dt / 2, 0},
              Stage{StageKind::rk4_mid, 0, 0, dt, dt / 3, t + dt / 2, 0},
              Stage{StageKind::rk4_last, 0, 0, dt / 6, 0, t + dt, 1}};
  } else {
    stages = {Stage{StageKind::ssp_first, 0, 0, dt, 0, t, 0.25 * 2.0 / 3.0},
              Stage{StageKind::ssp_stage, 0.75, 0.25, dt / 4, 0, t + dt, 2.0 / 3.0},
              Stage{StageKind::ssp_last, 1.0 / 3.0, 2.0 / 3.0, 2 * dt / 3, 0, t + dt / 2, 1}};
  }
  const int n = stages_per_step();
  if (!prepared_) {
    far_field_at(t);
    check_state(op_.prepare(u0_), t);
  }
  prepared_ = false;
  for (int s = 0; s < n; ++s) {
    const Stage& st = stages[std::size_t(s)];
    const double t_next = s + 1 < n ? stages[std::size_t(s + 1)].t : t + dt;
    far_field_at(t_next); // the ghosts of the new stage state
    const StageUpdate up{st.kind, st.a, st.b, st.d, st.e, &u0_, &stage_, &acc_};
    std::size_t bad = npos_cell;
    if (hooks) { // the interface's terms, by cell, into the fused update
      const Fields& w = op_.primitive();
      const FluidState state{
          grid_, eos_, {w[0], w[1], w[2], w[3], w[4]}, active_, star_pressure_floor()};
      interface_.terms.clear();
      hooks->add_fluxes(state, st.t, interface_);
      std::stable_sort(interface_.terms.begin(), interface_.terms.end(),
                       [](const CellTerm& a, const CellTerm& b) { return a.cell < b.cell; });
      bad = op_.residual_and_update(up, interface_.terms);
    } else {
      bad = op_.residual_and_update(up);
    }
    // The new stage state (after the last stage: the new U0) was checked on the way.
    check_state(bad, t_next);
    tally_clips(st.w, t_next);
  }
  time_ = t + dt;
  prepared_ = true; // the operator holds the primitives of u0_ for the next step
  if (share_conserved_) halo_->exchange(grid_, u0_);
}

void FluidSolver::tally_clips(double weight, double t_stage) {
  const StageClip& c = op_.last_clip();
  if (c.cells == 0) return;
  cavitation_.clipped_cell_stages += std::uint64_t(c.cells);
  // physics.md 6.3: the clip adds (p_min - p) / (gamma - 1) per volume at fixed rho and V.
  cavitation_.energy_added +=
      weight * grid_.full_domain_factor() * c.lift_volume / (eos_.gamma - 1.0);
  if (std::isnan(cavitation_.first_clip_time)) {
    cavitation_.first_clip_time = t_stage;
    if (c.first_cell != npos_cell) cavitation_.first_clip_position = grid_.centre(c.first_cell);
    op_.find_first_clip(false);
  }
}

void FluidSolver::far_field_at(double t) {
  if (!incident_ || t == far_field_time_) return; // the same exterior (kept by the operator)
  far_field_time_ = t;
  // A planar pulse reaching the lateral sides runs along them: with the ambient at rest outside,
  // the far field would answer it with a rarefaction of about half its pressure.
  op_.set_far_field([wave = *incident_, g = grid_.geometry(), t](const std::array<double, 3>& x) {
    return incident_field(wave, g, x, t);
  });
}

std::size_t FluidSolver::active_cells() const {
  const IndexBox b = grid_.interior();
  std::size_t n = 0;
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) n += active_[grid_.index(i, j, k)] ? 1 : 0;
  return n;
}

std::size_t FluidSolver::memory_bytes() const {
  return bytes(u0_) + bytes(stage_) + bytes(acc_) + 2 * bytes(op_.primitive()) +
         interface_.terms.capacity() * sizeof(CellTerm) + active_.capacity() +
         grid_.storage_cells() * sizeof(double);
}

Primitive sample_value(const SampleSum& sum) {
  if (sum.weight == 0.0) {
    const double nan = std::nan("");
    return {nan, nan, nan, nan, nan};
  }
  const Primitive& q = sum.weighted;
  const double w = sum.weight;
  return {q.rho / w, q.u / w, q.v / w, q.w / w, q.p / w};
}

SampleSum FluidSolver::sample_sum(std::array<double, 3> x) const {
  // The bracketing centres on the global grid (global interior indices), then the corners of
  // them that this box holds.
  std::array<int, 3> lo{}, hi{};
  std::array<double, 3> t{};
  for (int a = 0; a < grid_.dimensions(); ++a) {
    const auto centre = grid_.global_centres(a);
    const int first = 0, last = int(centre.size()) - 1;
    if (x[a] <= centre[first]) {
      lo[a] = hi[a] = first;
    } else if (x[a] >= centre[last]) {
      lo[a] = hi[a] = last;
    } else {
      int l = first, h = last;
      while (h - l > 1) {
        const int m = (l + h) / 2;
        (centre[m] <= x[a] ? l : h) = m;
      }
      lo[a] = l;
      hi[a] = h;
      t[a] = (x[a] - centre[l]) / (centre[h] - centre[l]);
    }
  }
  const auto g = grid_.ghosts();
  const auto n = grid_.cells_per_axis();
  const auto offset = grid_.offset();
  SampleSum sum;
  Primitive& acc = sum.weighted;
  for (int corner = 0; corner < 8; ++corner) {
    std::array<int, 3> s{};
    double w = 1.0;
    bool held = true;
    for (int a = 0; a < 3; ++a) {
      const bool up = (corner >> a) & 1;
      if (up && hi[a] == lo[a]) {
        w = 0.0;
        break;
      }
      const int local = (up ? hi[a] : lo[a]) - offset[a];
      held = held && local >= 0 && local < n[a];
      s[a] = local + g[a];
      w *= up ? t[a] : 1.0 - t[a];
    }
    if (w == 0.0 || !held) continue;
    const std::size_t c = grid_.index(s[0], s[1], s[2]);
    if (!active_[c]) continue;
    const Primitive q = cell_state(c);
    acc = {acc.rho + w * q.rho, acc.u + w * q.u, acc.v + w * q.v, acc.w + w * q.w, acc.p + w * q.p};
    sum.weight += w;
  }
  return sum;
}

Totals FluidSolver::totals() const {
  const IndexBox b = grid_.interior();
  double mass = 0.0, energy = 0.0, dp = 0.0, speed = 0.0;
#pragma omp parallel for if (grid_.parallel()) collapse(2) reduction(+ : mass, energy) reduction(max : dp, speed)
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (!active_[c]) continue;
        const double v = grid_.volume(c);
        mass += v * u0_[0][c];
        energy += v * u0_[4][c];
        const Primitive q = cell_state(c);
        dp = std::max(dp, std::abs(q.p - ambient_.p));
        speed = std::max(speed, std::sqrt(q.u * q.u + q.v * q.v + q.w * q.w));
      }
  const double f = grid_.full_domain_factor();
  return {f * mass, f * energy, dp, speed};
}

void FluidSolver::cell_fields(CellFields& out) const {
  const std::size_t n = grid_.interior_cells();
  out.rho.resize(n);
  out.p.resize(n);
  out.velocity.resize(3 * n);
  out.active.resize(n);
  const IndexBox b = grid_.interior();
  std::size_t m = 0;
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i, ++m) {
        const std::size_t c = grid_.index(i, j, k);
        const Primitive q = cell_state(c);
        out.rho[m] = q.rho;
        out.p[m] = q.p;
        out.velocity[3 * m] = q.u;
        out.velocity[3 * m + 1] = q.v;
        out.velocity[3 * m + 2] = q.w;
        out.active[m] = active_[c];
      }
}

std::vector<std::size_t> FluidSolver::set_active(std::span<const std::uint8_t> active) {
  if (active.size() != grid_.storage_cells())
    throw InputError(fmt::format("fluid: set_active needs {} flags (storage cells), got {}",
                                 grid_.storage_cells(), active.size()));
  if (halo_) { // the neighbours' cells next to the cuts, for the new cells' means
    share_conserved_ = true;
    halo_->exchange(grid_, u0_);
  }
  const IndexBox b = grid_.held(); // the interior, and on a distributed run the cut ghosts
  const auto st = grid_.strides();
  std::vector<std::size_t> swept;
  std::vector<std::uint8_t> next(active_);
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        next[c] = active[c] ? 1 : 0;
        if (next[c] && !active_[c] && grid_.is_interior(c)) swept.push_back(c);
      }
  for (const std::size_t c : swept) {
    Conserved sum{};
    int count = 0;
    for (int a = 0; a < grid_.dimensions(); ++a)
      for (const int side : {-1, 1}) {
        const std::size_t nb = std::size_t(std::ptrdiff_t(c) + side * st[a]);
        if (!grid_.is_global_interior(nb) || !active_[nb] || !next[nb]) continue;
        sum = {sum.rho + u0_[0][nb], sum.mx + u0_[1][nb], sum.my + u0_[2][nb], sum.mz + u0_[3][nb],
               sum.E + u0_[4][nb]};
        ++count;
      }
    const Conserved q = count > 0 ? Conserved{sum.rho / count, sum.mx / count, sum.my / count,
                                              sum.mz / count, sum.E / count}
                                  : to_conserved(ambient_, eos_);
    u0_[0][c] = q.rho;
    u0_[1][c] = q.mx;
    u0_[2][c] = q.my;
    u0_[3][c] = q.mz;
    u0_[4][c] = q.E;
  }
  active_ = std::move(next);
  op_.set_active(active_);
  prepared_ = false;
  if (halo_) halo_->exchange(grid_, u0_); // the new cells of the neighbours
  return swept;
}

std::vector<InterfaceFace> FluidSolver::interface_faces() const {
  const IndexBox b = grid_.interior();
  const auto st = grid_.strides();
  std::vector<InterfaceFace> faces;
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (!active_[c]) continue;
        for (int a = 0; a < grid_.dimensions(); ++a)
          for (const int side : {-1, 1}) {
            const std::size_t nb = std::size_t(std::ptrdiff_t(c) + side * st[a]);
            if (grid_.is_interior(nb) && !active_[nb]) faces.push_back({c, nb, a, side});
          }
      }
  return faces;
}

} // namespace shockfrac::fluid
