// Staggered fluid-solid integrator (physics.md 3.5).
#include "coupling/staggered.hpp"

#include "coupling/load_transfer.hpp"

#include <chrono>
#include <cmath>

namespace shockfrac::coupling {

namespace {
constexpr bool predict_wall_velocity = false;
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

StaggeredIntegrator::StaggeredIntegrator(fluid::FluidSolver& fluid, solid::SolidModel& solid,
                                         StaggeredOptions o)
    : fluid_(fluid), solid_(solid), options_(o) {
  x_ = std::make_unique<Intersector>(make_lattice(fluid_.grid()), options_.research_fraction);
  fluxes_ = std::make_unique<FiverFluxes>(*x_, options_.order);
  bin_ = 1.5 * fluid_.grid().min_width();
  const SolidSurface s = make_surface(solid_, solid_.displacements(), solid_.velocities());
  x_->search(s.surface);
  fluid_.set_active(x_->active());
  transfer_loads(s.surface);
  v_mid_prev_.assign(solid_.velocities().begin(), solid_.velocities().end());
}

void StaggeredIntegrator::transfer_loads(const Surface& motion) {
  const double t0 = now();
  const auto stars = interface_stars(*x_, fluid_, motion);
  p_now_ = gauss_pressures(solid_.wetted_faces(), stars, bin_, fluid_.options().ambient.p);
  times_.load_transfer += now() - t0;
}

void StaggeredIntegrator::step(double dt) {
  // 1. Solid t^n -> t^(n+1), sub-cycled, load extrapolated from p^(n-1), p^n.
  double t0 = now();
  const std::vector<double> u_n(solid_.displacements().begin(), solid_.displacements().end());
  substeps_ = std::max(1, int(std::ceil(dt / solid_.stable_dt() * (1.0 - 1e-12))));
  const double ds = dt / substeps_;
  bool topology = false;
  const bool extrapolate = have_prev_ && p_prev_.size() == p_now_.size();
  std::vector<double> p(p_now_.size());
  for (int k = 0; k < substeps_; ++k) {
    const double tau = k * ds; // load at the sub-step's displacement level
    if (solid_.gauss_points() == p_now_.size()) {
      const double a = extrapolate ? tau / dt_prev_ : 0.0;
      for (std::size_t g = 0; g < p.size(); ++g)
        p[g] = extrapolate ? p_now_[g] + a * (p_now_[g] - p_prev_[g]) : p_now_[g];
      solid_.set_face_pressure(p);
    }
    const solid::StepReport r = solid_.step(ds);
    ++solid_steps_;
    if (r.topology_changed) {
      topology = true;
      transfer_loads(make_surface(solid_, solid_.displacements(), solid_.velocities()).surface);
      p.assign(p_now_.size(), 0.0);
      solid_.set_face_pressure(p_now_);
    }
  }
  times_.solid += now() - t0;

  // 2. The interface at t^(n+1/2).
  t0 = now();
  const auto u1 = solid_.displacements();
  std::vector<double> u_mid(u1.size()), v_mid(u1.size());
  for (std::size_t i = 0; i < u1.size(); ++i) {
    u_mid[i] = 0.5 * (u_n[i] + u1[i]);
    v_mid[i] = (u1[i] - u_n[i]) / dt;
  }
  const SolidSurface mid = make_surface(solid_, u_mid, v_mid);
  if (x_->update(mid.surface, topology)) fluid_.set_active(x_->active());
  times_.intersector += now() - t0;

  // 3. Fluid t^n -> t^(n+1).
  t0 = now();
  fluid_.advance(dt, fluxes_.get());
  times_.fluid += now() - t0;

  // 4. Loads at t^(n+1): wall velocity extrapolated from the midpoints of this and the last step.
  std::vector<double> v_pred(v_mid);
  if (predict_wall_velocity && have_prev_ && v_mid_prev_.size() == v_mid.size()) {
    const double c = 0.5 * dt / (0.5 * (dt + dt_prev_));
    for (std::size_t i = 0; i < v_pred.size(); ++i) v_pred[i] += c * (v_mid[i] - v_mid_prev_[i]);
  }
  p_prev_ = p_now_;
  transfer_loads(make_surface(solid_, u1, v_pred).surface);
  v_mid_prev_ = std::move(v_mid);
  dt_prev_ = dt;
  have_prev_ = true;
}

} // namespace shockfrac::coupling
