// validate() of the solid options: the one check of every value (io adds file and line).
#include "solid/solid_options.hpp"

#include "core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string_view>

namespace shockfrac::solid {
namespace {

// `key` below solid., refused with `message` (which names the value where it helps).
void need(bool ok, std::string_view key, const std::string& message) {
  if (!ok) throw OptionError(fmt::format("solid.{}", key), message);
}

void need(bool ok, std::string_view key, std::string_view expected, double value) {
  need(ok, key, fmt::format("{}, got {}", expected, value));
}

void validate_body(const BodyOptions& b) {
  need(!(b.length <= 0.0), "body.length", "expected a positive length");
  need(!(b.diameter <= 0.0), "body.diameter", "expected a positive diameter");
  need(b.shape != BodyShape::gmsh || !b.file.empty(), "body.file",
       "shape: gmsh needs a .msh or .geo file");
  for (double x : b.offset)
    need(std::isfinite(x), "body.offset",
         fmt::format("expected finite lengths, got [{}, {}, {}] m", b.offset[0], b.offset[1],
                     b.offset[2]));
  const auto& a = b.rotate.axis;
  need(std::isfinite(b.rotate.angle), "body.rotate.angle", "expected an angle in degrees",
       b.rotate.angle);
  need(std::isfinite(a[0] + a[1] + a[2]) && a[0] * a[0] + a[1] * a[1] + a[2] * a[2] > 0.0,
       "body.rotate.axis",
       fmt::format("expected a non-zero direction [ax, ay, az], got [{}, {}, {}]", a[0], a[1],
                   a[2]));
}

// The Tuler-Butcher law (physics.md 1.4), its scatter (6.5), erosion and regularization (6.1).
void validate_damage(const DamageOptions& d) {
  const StrengthScatter& sc = d.scatter;
  if (sc.scattered())
    need(d.sigma_star > 0.0, "damage.sigma_star.median",
         fmt::format("expected a positive threshold, got {} Pa", d.sigma_star));
  else
    need(d.sigma_star >= 0, "damage.sigma_star", "expected a threshold >= 0", d.sigma_star);
  need(sc.modulus > 0.0 && std::isfinite(sc.modulus), "damage.sigma_star.modulus",
       "expected a positive Weibull modulus", sc.modulus);
  need(sc.correlation_length >= 0.0 && std::isfinite(sc.correlation_length),
       "damage.sigma_star.correlation_length",
       fmt::format("expected a length >= 0 (0: independent per element), got {} m",
                   sc.correlation_length));
  need(d.s > 0, "damage.s", "expected a positive exponent", d.s);
  need(d.alpha > 0, "damage.alpha", "expected a positive rate coefficient (Pa^-1 s^(-1/s))",
       d.alpha);
  need(d.D_c > 0 && d.D_c <= 1, "damage.D_c", "expected 0 < D_c <= 1", d.D_c);
  if (d.release_time)
    need(*d.release_time >= 0.0 && std::isfinite(*d.release_time), "damage.release_time",
         fmt::format("expected a time >= 0 (0: removed at once), got {} s", *d.release_time));
  const RegularizationOptions& r = d.regularization;
  need(r.length > 0.0, "damage.regularization.length",
       fmt::format("expected a positive length, got {} m", r.length));
  if (r.type == Regularization::nonlocal)
    need(std::isfinite(r.length), "damage.regularization.length", "expected a positive length (m)",
         r.length);
  need(r.update_interval >= 0.0, "damage.regularization.update_interval",
       fmt::format("expected a time >= 0 (0: l / C_L), got {} s", r.update_interval));
}

} // namespace

void validate(const SolidOptions& o) {
  validate_body(o.body);
  need(o.h > 0, "h", "expected a positive element size (m)", o.h);
  need(o.material.E > 0, "material.E", "expected a positive Young's modulus", o.material.E);
  need(o.material.nu > -1.0 && o.material.nu < 0.5, "material.nu", "expected -1 < nu < 0.5",
       o.material.nu);
  need(o.material.rho > 0, "material.rho", "expected a positive density", o.material.rho);
  validate_damage(o.damage);
  need(o.bulk_viscosity.linear >= 0, "bulk_viscosity.linear",
       "expected a coefficient >= 0 (0: off; explicit shock codes use 0.06)",
       o.bulk_viscosity.linear);
  need(o.bulk_viscosity.quadratic >= 0, "bulk_viscosity.quadratic",
       "expected a coefficient >= 0 (0: off; explicit shock codes use 1.5)",
       o.bulk_viscosity.quadratic);
  need(o.dt_safety > 0 && o.dt_safety <= 1, "dt_safety", "expected 0 < dt_safety <= 1",
       o.dt_safety);
  need(o.fracture_elements >= 1, "fracture_elements", "expected at least 1", o.fracture_elements);
  need(!(o.surface_energy < 0.0), "surface_energy", "expected a non-negative energy per area");
}

} // namespace shockfrac::solid
