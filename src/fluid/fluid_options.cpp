// validate() of the fluid options: the one check of every value (io adds file and line).
#include "fluid/fluid_options.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string>

namespace shockfrac::fluid {
namespace {

// A box's corners `lo` < `hi` (keys KEY.min, KEY.max), one coordinate per dimension.
void check_box(const std::vector<double>& lo, const std::vector<double>& hi, int n,
               const std::string& key) {
  for (const auto& [corner, name] : {std::pair{&lo, "min"}, std::pair{&hi, "max"}})
    if (static_cast<int>(corner->size()) != n)
      throw OptionError(
          key + "." + name,
          fmt::format("expected {} coordinate(s) for this geometry, got {}", n, corner->size()));
  for (int i = 0; i < n; ++i)
    if (!(hi[i] > lo[i]) || !std::isfinite(lo[i]) || !std::isfinite(hi[i]))
      throw OptionError(
          key + ".max",
          fmt::format("expected max > min in coordinate {}, got {} <= {}", i, hi[i], lo[i]));
}

void validate_initial(const InitialOptions& o) {
  for (const auto& [state, side] : {std::pair{&o.left, "left"}, std::pair{&o.right, "right"}})
    if (state->rho <= 0.0)
      throw OptionError(fmt::format("fluid.initial.{}.rho", side), "expected a positive density");
}

} // namespace

void validate_grid(const GridOptions& g, Geometry geometry) {
  const int n = dimensions(geometry);
  check_box(g.min, g.max, n, "fluid.grid");
  if (!(g.h > 0.0) || !std::isfinite(g.h))
    throw OptionError("fluid.grid.h", fmt::format("expected a positive spacing, got {} m", g.h));
  if (g.stretch < 1.0)
    throw OptionError("fluid.grid.stretch",
                      fmt::format("expected a ratio >= 1, got {}", g.stretch));
  if (!(g.stretch <= 2.0))
    throw OptionError("fluid.grid.stretch",
                      fmt::format("expected a ratio in [1, 2], got {}", g.stretch));
  if (g.refine) {
    check_box(g.refine_min, g.refine_max, n, "fluid.grid.refine");
    for (int i = 0; i < n; ++i)
      if (g.refine_min[i] < g.min[i] || g.refine_max[i] > g.max[i])
        throw OptionError("fluid.grid.refine",
                          "the refine box must lie inside the grid's min..max");
  }
  if (geometry == Geometry::axisymmetric && g.min[1] != 0.0)
    throw OptionError(
        "fluid.grid.min",
        fmt::format("the lower radial bound must be 0 (the axis), got {} m", g.min[1]));
  for (int a = 1; geometry == Geometry::three_d && a < 3; ++a) {
    const char* name = a == 1 ? "y" : "z";
    if (lower_side_is_symmetry(geometry, g.symmetry, a) && g.min[a] != 0.0)
      throw OptionError("fluid.grid.min",
                        fmt::format("the lower {0} bound must be 0, got {1} m: {0} = 0 is a "
                                    "symmetry plane (fluid.grid.symmetry); leave {0} out of it "
                                    "for a domain across the axis",
                                    name, g.min[a]));
    if (!lower_side_is_symmetry(geometry, g.symmetry, a) && !(g.min[a] < 0.0 && g.max[a] > 0.0))
      throw OptionError("fluid.grid.min",
                        fmt::format("the {0} bounds [{1}, {2}] m must hold {0} = 0: the incident "
                                    "wave's axis is y = z = 0 and {0} = 0 is no symmetry plane",
                                    name, g.min[a], g.max[a]));
  }
}

void validate(const FluidOptions& o) {
  validate_grid(o.grid, o.geometry);
  if (!(o.cfl > 0.0 && o.cfl <= 1.0))
    throw OptionError("time.cfl",
                      fmt::format("expected 0 < cfl <= 1 (RK4 and SSP-RK3 are unstable above 1), "
                                  "got {}",
                                  o.cfl));
  if (!(o.eos.gamma > 1.0) || !std::isfinite(o.eos.gamma))
    throw OptionError("fluid.eos.gamma", fmt::format("expected gamma > 1, got {}", o.eos.gamma));
  if (!(o.eos.p_inf >= 0.0) || !std::isfinite(o.eos.p_inf))
    throw OptionError("fluid.eos.p_inf",
                      fmt::format("expected p_inf >= 0, got {} Pa", o.eos.p_inf));
  if (!(o.ambient.rho > 0.0))
    throw OptionError("fluid.ambient.rho",
                      fmt::format("expected a positive density, got {} kg/m3", o.ambient.rho));
  if (!(o.ambient.p + o.eos.p_inf > 0.0))
    throw OptionError("fluid.ambient.p",
                      fmt::format("expected p + p_inf > 0, got p = {} Pa", o.ambient.p));
  validate_initial(o.initial);
  if (o.geometry == Geometry::one_d && (o.boundary.sides[3] || o.boundary.sides[5]))
    throw OptionError("fluid.boundary.lateral", "a 1d case has no lateral sides");
  const double p_min = o.cavitation.p_min;
  if (o.cavitation.model == CavitationModel::cutoff &&
      !(p_min > -o.eos.p_inf && p_min < o.ambient.p))
    throw OptionError("fluid.cavitation.p_min",
                      fmt::format("got {} Pa, expected -p_inf < p_min < ambient p "
                                  "({} Pa < p_min < {} Pa)",
                                  p_min, -o.eos.p_inf, o.ambient.p));
}

} // namespace shockfrac::fluid
