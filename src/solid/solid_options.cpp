// validate() of the solid options: the one check of every value (io adds file and line).
#include "solid/solid_options.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string_view>

namespace shockfrac::solid {

void validate(const SolidOptions& o) {
  auto need = [](bool ok, std::string_view key, std::string_view expected, double value) {
    if (!ok)
      throw OptionError(fmt::format("solid.{}", key), fmt::format("{}, got {}", expected, value));
  };
  need(o.h > 0, "h", "expected a positive element size (m)", o.h);
  need(o.material.E > 0, "material.E", "expected a positive Young's modulus", o.material.E);
  need(o.material.nu > -1.0 && o.material.nu < 0.5, "material.nu", "expected -1 < nu < 0.5",
       o.material.nu);
  need(o.material.rho > 0, "material.rho", "expected a positive density", o.material.rho);
  const DamageOptions& d = o.damage;
  need(d.sigma_star >= 0, "damage.sigma_star", "expected a threshold >= 0", d.sigma_star);
  if (d.scatter.scattered()) { // physics.md 6.5
    need(d.scatter.modulus > 0 && std::isfinite(d.scatter.modulus), "damage.sigma_star.modulus",
         "expected a positive Weibull modulus", d.scatter.modulus);
    need(d.scatter.correlation_length >= 0 && std::isfinite(d.scatter.correlation_length),
         "damage.sigma_star.correlation_length", "expected a length >= 0 (m)",
         d.scatter.correlation_length);
  }
  need(d.s > 0, "damage.s", "expected a positive exponent", d.s);
  need(d.alpha > 0, "damage.alpha", "expected a positive rate coefficient (Pa^-1 s^(-1/s))",
       d.alpha);
  need(d.D_c > 0 && d.D_c <= 1, "damage.D_c", "expected 0 < D_c <= 1", d.D_c);
  need(std::isfinite(d.release_time), "damage.release_time",
       "expected a time >= 0 s (or negative: auto)", d.release_time);
  if (d.regularization.type == Regularization::nonlocal)
    need(d.regularization.length > 0 && std::isfinite(d.regularization.length),
         "damage.regularization.length", "expected a positive length (m)", d.regularization.length);
  need(o.bulk_viscosity.linear >= 0, "bulk_viscosity.linear",
       "expected a coefficient >= 0 (0: off; explicit shock codes use 0.06)",
       o.bulk_viscosity.linear);
  need(o.bulk_viscosity.quadratic >= 0, "bulk_viscosity.quadratic",
       "expected a coefficient >= 0 (0: off; explicit shock codes use 1.5)",
       o.bulk_viscosity.quadratic);
  need(o.dt_safety > 0 && o.dt_safety <= 1, "dt_safety", "expected 0 < dt_safety <= 1",
       o.dt_safety);
  need(o.fracture_elements >= 1, "fracture_elements", "expected at least 1", o.fracture_elements);
}

} // namespace shockfrac::solid
