// Staggered fluid-solid integrator (physics.md 3.5).
#include "coupling/staggered.hpp"

#include "coupling/load_transfer.hpp"
#include "coupling/star_exchange.hpp"
#include "coupling/star_index.hpp"
#include "coupling/star_mirrors.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace shockfrac::coupling {

namespace {
// Normal velocity (along each face's outward normal) at every Gauss point into `out`, from nodal
// velocities v extrapolated by c (v + c (v - v_before); c = 0: v itself, v_before unread). Only
// the wetted faces' nodes are read.
void gauss_normal_velocity(std::span<const solid::SurfaceFace> faces, std::span<const double> v,
                           std::span<const double> v_before, double c_extrapolate, int nc,
                           std::vector<double>& out) {
  std::size_t total = 0;
  for (const auto& f : faces) total = std::max<std::size_t>(total, f.first_gauss + f.n_gauss);
  out.assign(total, 0.0);
  for (const auto& f : faces) {
    std::array<double, 3> vn{};
    for (int a = 0; a < f.n_nodes; ++a)
      for (int c = 0; c < nc; ++c) {
        const std::size_t d = std::size_t(f.nodes[a]) * nc + c;
        const double vd = c_extrapolate != 0.0 ? v[d] + c_extrapolate * (v[d] - v_before[d]) : v[d];
        vn[a] += vd * f.normal[c];
      }
    for (int g = 0; g < f.n_gauss; ++g) {
      double s = 0.0;
      for (int a = 0; a < f.n_nodes; ++a) s += f.gauss[g].shape[a] * vn[a];
      out[f.first_gauss + g] = s;
    }
  }
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

StaggeredIntegrator::StaggeredIntegrator(fluid::FluidSolver& fluid, solid::SolidModel& solid,
                                         StaggeredOptions o, const RankExchange* ranks,
                                         SolidRanks* solid_ranks)
    : fluid_(fluid), solid_(solid), options_(o), ranks_(ranks), solid_ranks_(solid_ranks) {
  x_ = std::make_unique<Intersector>(make_lattice(fluid_.grid(), ranks_ != nullptr),
                                     options_.research_fraction, options_.min_gap_cells, ranks_);
  fluxes_ = std::make_unique<FiverFluxes>(*x_, options_.order);
  double h = fluid_.grid().min_width();
  if (ranks_) ranks_->min(std::span<double>(&h, 1)); // the whole grid's
  bin_ = 1.5 * h;
  const Surface& s = surface_at(solid_.displacements(), solid_.velocities());
  x_->search(s);
  fluid_.set_active(x_->active());
  transfer_loads(s, solid_.velocities());
  v_mid_prev_.assign(solid_.velocities().begin(), solid_.velocities().end());
}

const Surface& StaggeredIntegrator::surface_at(std::span<const double> u,
                                               std::span<const double> v) {
  if (solid_ranks_) return solid_ranks_->surface_at(u, v);
  if (solid_.surface_version() != surface_version_) {
    surface_ = make_surface(solid_, u, v);
    surface_version_ = solid_.surface_version();
  } else {
    move_surface(solid_, u, v, surface_);
  }
  return surface_.surface;
}

void StaggeredIntegrator::transfer_loads(const Surface& motion, std::span<const double> v) {
  const double t0 = now();
  auto stars = interface_stars(*x_, fluid_, motion, options_.order);
  if (ranks_) stars = gather_stars(*x_, stars, *ranks_);
  // The far side of y = 0, z = 0 in 3D, of the axis r = 0 (the second coordinate) axisymmetric.
  const double reach = StarIndex::max_ring * bin_;
  if (fluid_.grid().geometry() == Geometry::three_d)
    add_mirror_images(stars, fluid_.grid().symmetry(), reach);
  else if (fluid_.grid().geometry() == Geometry::axisymmetric)
    add_mirror_images(stars, {.y = true, .z = false}, reach);
  GaussLoads g =
      gauss_loads(solid_.wetted_faces(), stars, bin_, fluid_.options().ambient.p, stars_);
  std::vector<double> w;
  gauss_normal_velocity(solid_.wetted_faces(), v, {}, 0.0, solid_.components(), w);
  p_now_ = std::move(g.p);
  z_now_ = std::move(g.impedance);
  q_now_.resize(p_now_.size());
  for (std::size_t i = 0; i < p_now_.size(); ++i) q_now_[i] = p_now_[i] - z_now_[i] * w[i];
  times_.load_transfer += now() - t0;
}

void StaggeredIntegrator::step(double dt) {
  // 1. Solid t^n -> t^(n+1), sub-cycled: load q (extrapolated) + Z* u_n (current velocity).
  double t0 = now();
  const std::vector<double> u_n(solid_.displacements().begin(), solid_.displacements().end());
  substeps_ = std::max(1, int(std::ceil(dt / solid_.stable_dt() * (1.0 - 1e-12))));
  const double ds = dt / substeps_;
  bool topology = false;
  double coupling_seconds = 0.0; // re-intersection and loads after erosion, inside the sub-steps
  bool extrapolate =
      options_.extrapolate_load && have_prev_ && q_prev_.size() == q_now_.size() && dt_prev_ > 0.0;
  std::vector<double> p(p_now_.size());
  for (int k = 0; k < substeps_; ++k) {
    if (solid_.gauss_points() == p_now_.size()) {
      // Load at the sub-step's u level, extrapolated over at most one previous step (after a
      // much shorter step, e.g. one cut to reach an output time, a longer reach amplifies noise).
      const double a = extrapolate ? std::min(k * ds / dt_prev_, 1.0) : 0.0;
      // The wall velocity at the sub-step's displacement level: the last half-step velocity,
      // extrapolated from the one before (second order; the lag alone is first order).
      const auto v = solid_.velocities();
      const bool predict =
          options_.predict_wall_velocity && v_half_prev_.size() == v.size() && ds_before_ > 0.0;
      const double c = predict ? ds_last_ / (ds_last_ + ds_before_) : 0.0;
      gauss_normal_velocity(solid_.wetted_faces(), v, v_half_prev_, c, solid_.components(), w_sub_);
      for (std::size_t g = 0; g < p.size(); ++g) {
        const double q = extrapolate ? q_now_[g] + a * (q_now_[g] - q_prev_[g]) : q_now_[g];
        p[g] = q + z_now_[g] * w_sub_[g];
      }
      solid_.set_face_pressure(p);
    }
    v_half_prev_.assign(solid_.velocities().begin(), solid_.velocities().end());
    const solid::StepReport r = solid_ranks_ ? solid_ranks_->step(ds) : solid_.step(ds);
    ds_before_ = ds_last_;
    ds_last_ = ds;
    ++solid_steps_;
    if (r.topology_changed) {
      topology = true;
      // New wetted faces: re-intersect before the loads, whose crossings index the surface.
      // Timed as the intersector's and the load transfer's, not the solid's.
      const double tx = now();
      const Surface& now_surface = surface_at(solid_.displacements(), solid_.velocities());
      if (x_->update(now_surface, true)) fluid_.set_active(x_->active());
      times_.intersector += now() - tx;
      transfer_loads(now_surface, solid_.velocities());
      coupling_seconds += now() - tx;
      q_prev_.clear();
      extrapolate = false; // the wetted faces changed: no previous load to extrapolate from
      p.assign(p_now_.size(), 0.0);
      solid_.set_face_pressure(p_now_);
    }
  }
  times_.solid += now() - t0 - coupling_seconds;

  // 2. The interface at t^(n+1/2).
  t0 = now();
  const auto u1 = solid_.displacements();
  std::vector<double> u_mid(u1.size()), v_mid(u1.size());
  for (std::size_t i = 0; i < u1.size(); ++i) {
    u_mid[i] = 0.5 * (u_n[i] + u1[i]);
    v_mid[i] = (u1[i] - u_n[i]) / dt;
  }
  if (x_->update(surface_at(u_mid, v_mid), topology)) fluid_.set_active(x_->active());
  times_.intersector += now() - t0;

  // 3. Fluid t^n -> t^(n+1).
  t0 = now();
  fluid_.advance(dt, fluxes_.get());
  times_.fluid += now() - t0;

  // 4. Loads at t^(n+1): wall velocity extrapolated from the midpoints of this and the last step.
  std::vector<double> v_pred(v_mid);
  if (options_.predict_wall_velocity && have_prev_ && v_mid_prev_.size() == v_mid.size()) {
    const double c = 0.5 * dt / (0.5 * (dt + dt_prev_));
    for (std::size_t i = 0; i < v_pred.size(); ++i) v_pred[i] += c * (v_mid[i] - v_mid_prev_[i]);
  }
  q_prev_ = q_now_;
  transfer_loads(surface_at(u1, v_pred), v_pred);
  v_mid_prev_ = std::move(v_mid);
  dt_prev_ = dt;
  have_prev_ = true;
}

} // namespace shockfrac::coupling
