// The fluid solver the driver and the coupling use (physics.md 1.1, 2.2, 3.1): grid, state,
// initial condition, CFL step, RK4/SSP-RK3 stepping with embedded-boundary hooks, probes, totals
// and the views VTK output needs.
#pragma once

#include "core/state_archive.hpp"
#include "fluid/cavitation.hpp"
#include "fluid/fields.hpp"
#include "fluid/fluid_options.hpp"
#include "fluid/fv_operator.hpp"
#include "fluid/grid.hpp"
#include "fluid/halo_exchange.hpp"
#include "fluid/interface_fluxes.hpp"
#include "fluid/stiffened_gas.hpp"
#include "waveform/incident_shock.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace shockfrac::fluid {

/// Scalars over the full domain (axisymmetric: times 2 pi; 3D: times 2 per symmetry plane).
struct Totals {
  double mass = 0.0;           // kg (1D: per m2, 2D: per m)
  double energy = 0.0;         // J, total (internal + kinetic)
  double max_overpressure = 0; // Pa, max |p - p_ambient| over active cells
  double max_speed = 0.0;      // m/s, max |V|
};

/// Interior cell fields in x-fastest order (resized by the call).
struct CellFields {
  std::vector<double> rho;          // kg/m3
  std::vector<double> p;            // Pa
  std::vector<double> velocity;     // m/s, (u, v, w) interleaved
  std::vector<std::uint8_t> active; // 1 fluid, 0 inside the body
};

/// A share of a probe's interpolation (FluidSolver::sample_sum): the weighted sum of the corner
/// states a box holds and their weight. Boxes' shares add up to the whole grid's.
struct SampleSum {
  Primitive weighted{};
  double weight = 0.0;
};
/// The sample of summed shares: weighted / weight, NaN where no active corner had weight.
Primitive sample_value(const SampleSum& sum);

/// Bytes of solver storage per interior cell for a grid (for `shockfrac check`).
double estimated_bytes_per_cell(const Grid& grid);

class FluidSolver {
public:
  /// Validates the options (InputError naming the key) and sets the initial condition;
  /// `incident`: the incident wave of an incident_shock initial state (incident_wave()).
  /// A distributed run's rank holds only `box` of the grid, its cut sides filled by `halo`.
  FluidSolver(const FluidOptions& options, std::optional<waveform::IncidentShock> incident,
              const GridBox& box = {}, HaloExchange* halo = nullptr);

  /// CFL step (s): cfl / max over active cells of sum_d (|u_d| + c) / dx_d.
  double stable_dt() const;
  /// One step of the chosen Runge-Kutta scheme; `hooks` adds interface fluxes every stage. The
  /// cavitation cut-off (physics.md 6.3) clips every stage state and is tallied.
  /// Throws NumericalError (cell position, time, field) on a non-finite or inadmissible state.
  void advance(double dt, InterfaceFluxes* hooks = nullptr);
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  int stages_per_step() const;
  std::size_t cells() const { return grid_.interior_cells(); }
  std::size_t active_cells() const;
  std::size_t memory_bytes() const;

  /// Multilinear interpolation of cell-centre primitives (rho, u, v, w, p; p absolute) at x (m),
  /// over active cells; points outside the centres are clamped to the nearest centre.
  Primitive sample(std::array<double, 3> x) const { return sample_value(sample_sum(x)); }
  /// This box's share of sample(x) on the global grid.
  SampleSum sample_sum(std::array<double, 3> x) const;
  Totals totals() const;
  /// What the cavitation cut-off did so far (zero with model none).
  const CavitationTally& cavitation() const { return cavitation_; }
  /// The floor of wall star pressures (Pa): p_min with the cut-off, -infinity with none.
  double star_pressure_floor() const { return pressure_floor(options_.cavitation); }

  /// Node coordinates of an axis (interior cells + 1; a single 0 on an inactive axis).
  std::span<const double> node_coordinates(int axis) const { return grid_.nodes(axis); }
  void cell_fields(CellFields& out) const;

  const Grid& grid() const { return grid_; }
  const StiffenedGas& eos() const { return eos_; }
  const FluidOptions& options() const { return options_; }

  /// Cell access by storage index (interior cells).
  Primitive cell_state(std::size_t cell) const;
  void set_cell(std::size_t cell, const Primitive& q);
  /// Sets every interior cell from f(cell centre).
  void set_state(const std::function<Primitive(const std::array<double, 3>&)>& f);

  /// Embedded boundary: active flags per storage cell (interior ones are used; ghosts stay
  /// active). Cells that turn active are initialised from the mean of their previously active
  /// face neighbours (ambient if none); their storage indices are returned.
  /// A distributed run's box (design.md 6) also takes the flags of the ghosts on its cut sides
  /// (the neighbours' cells), and from then on keeps those ghosts' conserved state (cell_state())
  /// the neighbours' after every call and every step: collective, every rank calls it.
  std::vector<std::size_t> set_active(std::span<const std::uint8_t> active);
  std::span<const std::uint8_t> active() const { return active_; }
  /// Faces between an active interior cell and an inactive interior neighbour.
  std::vector<InterfaceFace> interface_faces() const;

  /// Checkpoint (physics.md 6.6): conserved and Runge-Kutta arrays, the operator's primitives,
  /// active flags, time and cavitation tally, under `prefix`. Restoring needs a solver built
  /// from the same options; the next step then continues bit for bit.
  void save_state(core::StateArchive& archive, const std::string& prefix) const;
  void restore_state(const core::StateArchive& archive, const std::string& prefix);

private:
  template <class Io, class Self>
  static void visit_state(Io& io, Self& self);
  void check_state(std::size_t bad, double t_stage) const;
  /// Adds the operator's last stage clip, its energy weighted by `weight`, to the tally.
  void tally_clips(double weight, double t_stage);
  /// The far field of the ghosts filled next: the incident wave's free field at time t, if any.
  void far_field_at(double t);

  FluidOptions options_;
  Grid grid_;
  StiffenedGas eos_;
  Primitive ambient_;
  FvOperator op_;
  Fields u0_, stage_, acc_;
  Residual interface_; // the interface's terms of a stage (coupled runs)
  std::vector<std::uint8_t> active_;
  std::optional<waveform::IncidentShock> incident_; // the far field's exterior, if any
  HaloExchange* halo_ = nullptr;                    // a distributed run's, or null
  bool share_conserved_ = false; // exchange u0_'s ghosts on cut sides (after set_active)
  CavitationTally cavitation_;
  double time_ = 0.0;
  double far_field_time_ = std::nan(""); // the time of the far field's exterior last set
  bool prepared_ = false;                // the operator's primitives match u0_
};

} // namespace shockfrac::fluid
