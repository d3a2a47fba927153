// Options of the solid model (case file `solid:` block); defaults from physics.md (BegoStone S3).
#pragma once

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "solid/material.hpp"
#include "solid/strength_field.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace shockfrac::solid {

enum class BodyShape { cylinder, gmsh };

/// A rotation of the body about an axis through the origin of its own frame (right-handed).
struct BodyRotation {
  Vec3 axis{1.0, 0.0, 0.0};
  double angle = 0.0; // degrees
};

/// The body in its own frame (the cylinder: axis along x, proximal face centre at the origin),
/// then placed: x' = R x + offset. `symmetry` is the domain's (fluid.grid.symmetry): the 3D body
/// is meshed or read as the part on the positive side of each plane, which it must not cross.
struct BodyOptions {
  BodyShape shape = BodyShape::cylinder;
  double length = 10.34e-3;  // m, along x, proximal face at x = 0
  double diameter = 9.43e-3; // m
  std::string file;          // Gmsh .msh (format 4.1) when shape = gmsh
  Vec3 offset{};             // m
  BodyRotation rotate{};
  SymmetryPlanes symmetry{};
  bool placed() const { return offset != Vec3{} || rotate.angle != 0.0; }
};

enum class DamageModel { none, tuler_butcher };

enum class Regularization { local, nonlocal };

/// How damage is driven (physics.md 6.1): local, each element by its own sigma_1 (the paper's), or
/// nonlocal, by the weighted average of sigma_1 over the intact elements within `length`.
struct RegularizationOptions {
  Regularization type = Regularization::nonlocal;
  double length = 0.1e-3; // m, the material length l (nonlocal only)
  /// s: the average is updated from the mean sigma_1 of the passes of this much time (at least
  /// one step); 0: l / C_L, the time a P wave takes to cross the kernel's radius.
  double update_interval = 0.0;
};

/// The damage model: the Tuler-Butcher law (physics.md 1.4; its parameters sigma_star, s, alpha,
/// D_c) with how it acts on the body.
struct DamageOptions : TulerButcher {
  DamageModel model = DamageModel::tuler_butcher;
  StrengthScatter scatter{};     // physics.md 6.5: statistical specimens (sigma_star their median)
  bool degrade_stiffness = true; // E = E0 (1 - D); false: passive damage (verification only)
  RegularizationOptions regularization{};
  /// s: a failed element (D >= D_c) releases its stress, its stiffness falling linearly to zero
  /// over this time, and is then removed; 0: removed at once (the paper's erosion). Absent: auto
  /// (release_time() below).
  std::optional<double> release_time;
  /// Elements that erosion leaves dangling (at most one intact face neighbour and a corner no
  /// other intact element holds) fail too. Absent: auto, on with nonlocal damage.
  std::optional<bool> erode_dangling;
};

enum class AxisymmetricElement { tri3, quad4 };

/// Optional bulk (artificial) viscosity: in a compressing element (volumetric strain rate d < 0)
/// the pressure q = rho h (linear C_L |d| + quadratic h d^2) is added to the stress (h: the
/// element's smallest altitude). Off by default. The stable step shrinks by sqrt(1 + xi^2) - xi,
/// xi the damping ratio of the highest mode for linear + 0.01 quadratic (a rate h |d| / C_L up
/// to 0.01; a faster compression stops the run).
struct BulkViscosityOptions {
  double linear = 0.0;    // c1, dimensionless (explicit shock codes: 0.06)
  double quadratic = 0.0; // c2, dimensionless (explicit shock codes: 1.5)
  bool enabled() const { return linear > 0.0 || quadratic > 0.0; }
};

struct SolidOptions;
/// The release time in force (s): the given one, or auto: 0 with local damage (the paper's
/// erosion) and, nonlocal, the time a crack running at half the Rayleigh speed needs to cross l
/// (C_R from Viktorov's C_T (0.862 + 1.14 nu) / (1 + nu)).
double release_time(const SolidOptions& o);

struct SolidOptions {
  BodyOptions body{};
  double h = 0.03e-3; // m, target element size
  AxisymmetricElement element = AxisymmetricElement::tri3;
  ElasticMaterial material{};
  DamageOptions damage{};
  BulkViscosityOptions bulk_viscosity{};
  double dt_safety = 0.9;        // fraction of the element-wise stable step
  int fracture_elements = 5;     // first eroded elements averaged for the fracture location
  double surface_energy = 21.88; // J/m2, gamma_s of the Griffith estimate (gypsum, physics.md 5)
};

/// Throws OptionError (naming the case key solid.*, the value and what was expected) for a value
/// out of range.
void validate(const SolidOptions& options);

/// erode_dangling in force: the given one, or auto (on with nonlocal damage).
inline bool erode_dangling(const SolidOptions& o) {
  return o.damage.erode_dangling.value_or(o.damage.regularization.type == Regularization::nonlocal);
}

inline double release_time(const SolidOptions& o) {
  const auto& d = o.damage;
  if (d.release_time) return *d.release_time;
  if (d.regularization.type == Regularization::local) return 0.0;
  const double nu = o.material.nu,
               C_T = std::sqrt(o.material.E / (2.0 * (1.0 + nu)) / o.material.rho);
  const double C_R = C_T * (0.862 + 1.14 * nu) / (1.0 + nu);
  return d.regularization.length / (0.5 * C_R);
}

} // namespace shockfrac::solid
