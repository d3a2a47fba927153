// Options of the fluid solver (case file `fluid:` and `shock:` blocks); defaults from physics.md.
#pragma once

#include "core/geometry.hpp"
#include "core/stiffened_gas.hpp"
#include "waveform/water.hpp"
#include "waveform/waveform_spec.hpp"

#include <array>
#include <optional>
#include <vector>

namespace shockfrac::fluid {

struct AmbientOptions {
  double rho = 1000.0; // kg/m3
  double p = 1e5;      // Pa
};

/// Cell-centred Cartesian grid: uniform spacing h inside the refine box (everywhere without one),
/// geometrically stretched by `stretch` per cell outside it. One coordinate per dimension.
struct GridOptions {
  std::vector<double> min;        // m
  std::vector<double> max;        // m
  double h = 0.05e-3;             // m
  bool refine = false;            // a refine box is given
  std::vector<double> refine_min; // m
  std::vector<double> refine_max; // m
  double stretch = 1.08;          // growth ratio of consecutive cells outside the box
  SymmetryPlanes symmetry{};      // 3d: the planes among y = 0, z = 0 that bound the domain
};

enum class FluxScheme { hllc, exact, roe };
/// Reconstruction: MUSCL with a slope limiter (none = first order), or mp5 (fifth-order
/// monotonicity-preserving face values, three ghost layers).
enum class Limiter { none, minmod, van_leer, mc, superbee, mp5 };
enum class Integrator { rk4, ssprk3 };

struct SchemeOptions {
  FluxScheme flux = FluxScheme::hllc;
  Limiter limiter = Limiter::van_leer;
  Integrator integrator = Integrator::rk4;
};

enum class FarField { non_reflecting, outflow };

/// The condition on one side of the box: slip wall (also symmetry), zero-gradient outflow, or the
/// non-reflecting characteristic far field.
enum class SideCondition { slip_wall, outflow, non_reflecting };

/// Defaults: symmetry (slip wall) on the axis r = 0 (axisymmetric) and on the declared symmetry
/// planes y = 0, z = 0 (3D lower bounds, GridOptions::symmetry), `far_field` on every other side.
/// `sides` overrides single sides (order x-, x+, y-, y+, z-, z+); the case file need not expose it.
struct BoundaryOptions {
  FarField far_field = FarField::non_reflecting;
  std::array<std::optional<SideCondition>, 6> sides{};
};

enum class InitialType { ambient, incident_shock, riemann };

struct InitialOptions {
  InitialType type = InitialType::incident_shock;
  double x0 = 0.0;                 // m, split position of a riemann initial state
  State1D left{1000.0, 0.0, 1e5};  // kg/m3, m/s along x, Pa
  State1D right{1000.0, 0.0, 1e5}; // kg/m3, m/s along x, Pa
};

/// The incident wave (physics.md 2.2): waveform, front position at t = 0, radial profile.
struct ShockOptions {
  waveform::WaveformSpec waveform{};
  double front = -3e-3; // m
  waveform::RadialProfile radial_profile = waveform::RadialProfile::none;
  waveform::IncidentVelocity incident_velocity = waveform::IncidentVelocity::simple_wave;
};

/// Water under tension (physics.md 6.3). `cutoff` (the default, as in M2C): after every
/// Runge-Kutta stage a cell with p < p_min gets p = p_min (density and velocity kept), a
/// reconstructed face state below p_min falls back to the cell average, and wall star pressures
/// are held at >= p_min. `none` (the paper's): the run stops when p + p_inf <= 0.
enum class CavitationModel { cutoff, none };

struct CavitationOptions {
  CavitationModel model = CavitationModel::cutoff;
  double p_min = -27e6; // Pa; -p_inf < p_min < ambient p
};

struct FluidOptions {
  Geometry geometry = Geometry::axisymmetric;
  StiffenedGas eos{};
  AmbientOptions ambient{};
  GridOptions grid{};
  SchemeOptions scheme{};
  BoundaryOptions boundary{};
  InitialOptions initial{};
  CavitationOptions cavitation{};
  double cfl = 0.5;
};

/// Throws OptionError (naming the case key, the value and what was expected) for a value out of
/// range: time.cfl, fluid.eos, fluid.ambient, fluid.initial, fluid.boundary, fluid.cavitation,
/// and the grid (validate_grid).
void validate(const FluidOptions& options);
/// The one check of the grid's bounds, spacing, stretch and refine box for `geometry` (keys
/// fluid.grid.*), run by validate() and by fluid::Grid's constructor.
void validate_grid(const GridOptions& grid, Geometry geometry);

/// The ambient water of these options: their stiffened gas at rest at the ambient state.
inline waveform::Water ambient_water(const FluidOptions& o) {
  return {o.eos, o.ambient.rho, o.ambient.p};
}

} // namespace shockfrac::fluid
