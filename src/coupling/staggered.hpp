// The staggered explicit-explicit fluid-solid integrator (physics.md 3.5). Solid displacements
// live at fluid levels t^n, solid velocities at t^(n+1/2). One coupled step of size dt:
//   1. solid t^n -> t^(n+1) (central difference, sub-cycled into the fewest equal sub-steps not
//      above the solid's stable step) under the fluid load p^n: this is the velocity update
//      t^(n-1/2) -> t^(n+1/2) loaded by the fluid pressure at t^n. Across sub-steps the load is
//      split as p* = q + Z* u_n (u_n: the wall's normal velocity, Z* = rho* c*): the incoming
//      part q is extrapolated linearly from q^(n-1), q^n, the wall's own response Z* u_n is
//      re-evaluated with the solid's current velocity every sub-step. (Holding or extrapolating
//      p* itself over sub-steps lags the fluid's radiation damping by a fluid step, which drives
//      an odd-even instability of the wetted nodes.) With one sub-step this is exactly p^n;
//   2. intersector refresh (or re-search, swept cells) at the midpoint: positions
//      (u^n + u^(n+1)) / 2, velocities (u^(n+1) - u^n) / dt, i.e. the interface at t^(n+1/2);
//   3. fluid t^n -> t^(n+1) with the FIVER fluxes against that interface;
//   4. load transfer: star pressures from the fluid at t^(n+1) against the wall velocity
//      extrapolated to t^(n+1), at the Gauss points of the wetted faces, as gauge pressure
//      (minus the ambient pressure: the body's reference state is pre-stressed by it).
// Second order in dt: every exchange is evaluated at the midpoint of the interval it drives.
#pragma once

#include "coupling/coupling_options.hpp"
#include "coupling/intersector.hpp"
#include "coupling/solid_ranks.hpp"
#include "coupling/solver_adapters.hpp"
#include "coupling/star_index.hpp"
#include "fluid/fluid_solver.hpp"
#include "solid/solid_model.hpp"

#include <memory>
#include <span>
#include <vector>

namespace shockfrac::coupling {

/// Wall-clock seconds per part of the coupled step.
struct CouplingTimes {
  double fluid = 0, solid = 0, intersector = 0, load_transfer = 0;
};

class StaggeredIntegrator {
public:
  /// Classifies the cells, marks the inactive ones in the fluid and computes the loads at t = 0.
  /// `ranks`: a distributed run (design.md 6), the fluid a box of the grid and the solid the
  /// same on every rank; the intersector works on the box and the loads come from every rank's
  /// stars (star_exchange.hpp). Collective then: every rank makes the same calls.
  /// `solid_ranks`: the solid partitioned over the ranks, `solid` this rank's piece (null: the
  /// whole solid on every rank).
  StaggeredIntegrator(fluid::FluidSolver& fluid, solid::SolidModel& solid, StaggeredOptions o,
                      const RankExchange* ranks = nullptr, SolidRanks* solid_ranks = nullptr);

  double time() const { return fluid_.time(); }
  /// The fluid's CFL step (the solid is sub-cycled inside it).
  double stable_dt() const { return fluid_.stable_dt(); }
  void step(double dt);

  const Intersector& intersector() const { return *x_; }
  const FiverFluxes& fluxes() const { return *fluxes_; }
  const CouplingTimes& times() const { return times_; }
  int last_substeps() const { return substeps_; }
  std::size_t solid_steps() const { return solid_steps_; }
  /// Gauge pressures at the solid's Gauss points at the current fluid time.
  const std::vector<double>& loads() const { return p_now_; }

  /// Checkpoint (physics.md 6.6): the lagged loads, previous velocities and step sizes, the
  /// intersector and the flux counters (the fluid and the solid save themselves).
  void save_state(core::StateArchive& archive, const std::string& prefix) const;
  void restore_state(const core::StateArchive& archive, const std::string& prefix);

private:
  template <class Io, class Self>
  static void visit_state(Io& io, Self& self);
  void transfer_loads(const Surface& motion, std::span<const double> v);
  /// The wetted surface at u and v, its faces rebuilt only when the solid's changed.
  const Surface& surface_at(std::span<const double> u, std::span<const double> v);

  fluid::FluidSolver& fluid_;
  solid::SolidModel& solid_;
  StaggeredOptions options_;
  const RankExchange* ranks_ = nullptr;
  SolidRanks* solid_ranks_ = nullptr;
  std::unique_ptr<Intersector> x_;
  std::unique_ptr<FiverFluxes> fluxes_;
  std::vector<double> p_now_, v_mid_prev_, v_half_prev_;
  double ds_last_ = 0.0, ds_before_ = 0.0;     // the last two solid step sizes
  std::vector<double> z_now_, q_now_, q_prev_; // impedance and incoming part per Gauss point
  std::vector<double> w_sub_;                  // a sub-step's wall normal velocity, reused
  SolidSurface surface_;                       // of the solid's surface_version_
  std::unique_ptr<StarIndex> stars_;           // the last loads' star index
  std::uint64_t surface_version_ = ~std::uint64_t(0);
  double dt_prev_ = 0.0, bin_ = 0.0;
  bool have_prev_ = false;
  int substeps_ = 0;
  std::size_t solid_steps_ = 0;
  CouplingTimes times_{};
};

} // namespace shockfrac::coupling
