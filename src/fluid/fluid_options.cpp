// validate() of the fluid options: the one check of every value (io adds file and line).
#include "fluid/fluid_options.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace shockfrac::fluid {

void validate(const FluidOptions& o) {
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
  const double p_min = o.cavitation.p_min;
  if (o.cavitation.model == CavitationModel::cutoff &&
      !(p_min > -o.eos.p_inf && p_min < o.ambient.p))
    throw OptionError("fluid.cavitation.p_min",
                      fmt::format("got {} Pa, expected -p_inf < p_min < ambient p "
                                  "({} Pa < p_min < {} Pa)",
                                  p_min, -o.eos.p_inf, o.ambient.p));
}

} // namespace shockfrac::fluid
