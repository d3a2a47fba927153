// The explicit finite-element solid (physics.md 1.2, 1.4, 3.3, 3.4): mesh, elastic-damage material,
// central-difference stepping, symmetry, wetted-surface pressure loads, damage and erosion.
#pragma once

#include "core/state_archive.hpp"
#include "solid/material.hpp"
#include "solid/mesh.hpp"
#include "solid/point_locator.hpp"
#include "solid/solid_fields.hpp"
#include "solid/solid_options.hpp"
#include "solid/surface.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace shockfrac::solid {

/// One eroded element: when, where (centroid), the mass (kg) and momentum (kg m/s) taken off its
/// nodes (the modelled part: slice or full revolution).
struct ErosionEvent {
  double time = 0.0;
  std::uint32_t element = 0;
  Vec3 position{};
  double mass_removed = 0.0;
  Vec3 momentum_removed{};
};

/// The elements close to fracture when the first one eroded (D >= fraction x D_c, the eroded
/// ones included): where the first crack could almost equally have formed.
struct CriticalZone {
  static constexpr double fraction = 0.9;
  std::size_t elements = 0;
  Vec3 min{}, max{}; // m, bounding box of their centroids (modelled part)
};

struct StepReport {
  bool topology_changed = false; // elements eroded: the wetted surface was rebuilt
  std::size_t eroded = 0;        // elements eroded in this step
};

/// The solid's energy budget (physics.md 6.2), J, full body, at `time`: the last time level whose
/// half-step velocities on both sides are known (one step before SolidModel::time()). From rest,
/// W_in = E_k + E_s + E_d + E_er + E_q to round-off for constant steps (explicit_dynamics.cpp).
struct EnergyBalance {
  double time = 0.0;           // s
  double W_in = 0.0;           // work of the external (surface) load
  double E_k = 0.0, E_s = 0.0; // kinetic and strain energy of the intact body
  double E_d = 0.0;            // released by damage: (1/2) eps : C0 : eps dD
  double E_er = 0.0;           // kinetic and strain energy removed by erosion
  double E_q = 0.0;            // dissipated by the bulk viscosity
  double E_0 = 0.0;            // of the initial state (0 from rest)
  double W_in_max = 0.0;       // max of W_in over the run
  double residual_max = 0.0;   // max |residual()| over the run
  double residual() const { return W_in + E_0 - (E_k + E_s + E_d + E_er + E_q); }
};

/// The damage one shot leaves for the next (physics.md 6.4): D per element and which elements
/// are gone (eroded, or failed and still releasing: at rest both are removed).
struct DamageHistory {
  std::vector<double> D;
  std::vector<std::uint8_t> removed;
};

/// Maximum principal stress with where (element centroid) and when.
struct PeakStress {
  double value = 0.0; // Pa
  Vec3 position{};    // m
  double time = 0.0;  // s
  std::uint32_t element = 0;
};

class SolidModel {
public:
  /// Builds (cylinder) or reads (gmsh) the mesh. InputError for invalid options.
  SolidModel(const SolidOptions& options, Geometry geometry);
  /// A prepared mesh (tests, user code); options.body is ignored.
  SolidModel(Mesh mesh, const SolidOptions& options);
  ~SolidModel();
  SolidModel(SolidModel&&) noexcept;
  SolidModel& operator=(SolidModel&&) noexcept;

  // Time stepping. Displacements live at time(), velocities at time() - dt/2.
  double critical_dt() const;      // s: 2 / max element omega (element-wise eigenvalue bound)
  double stable_dt() const;        // s: dt_safety * critical_dt()
  double min_element_size() const; // m (smallest altitude), for reporting
  /// One central-difference step with the load currently set (read as the load at time()), then
  /// damage and erosion. InputError if dt > stable_dt() or dt <= 0.
  StepReport step(double dt);
  double time() const;
  std::size_t steps() const;

  // Loads on the wetted surface (rebuilt after erosion; pressures of surviving faces are kept,
  // newly exposed faces start at 0 unless the last call was set_uniform_pressure).
  std::span<const SurfaceFace> wetted_faces() const;
  std::size_t gauss_points() const;      // size of the span set_face_pressure takes
  std::uint64_t surface_version() const; // changes whenever wetted_faces() is rebuilt
  /// Pa at every Gauss point (face.first_gauss + g). InputError on a size mismatch.
  void set_face_pressure(std::span<const double> p_at_gauss_points);
  /// Pa on the faces tagged `face_tag` (proximal | distal | lateral | wetted = all), 0 elsewhere.
  void set_uniform_pressure(std::string_view face_tag, double p);
  /// A roller: zero normal displacement on the (planar, axis-aligned) faces tagged `face_tag`,
  /// e.g. lateral in axisymmetry for a uniaxial-strain column. InputError for curved faces.
  void add_roller(std::string_view face_tag);
  std::span<const double> external_force() const; // N per dof (components() per node)
  std::vector<double> internal_force() const;     // N per dof, at time()

  // Mesh, material, state.
  Geometry geometry() const;
  const Mesh& mesh() const;
  const ElasticDamageMaterial& material() const;
  const SolidOptions& options() const;
  int components() const; // displacement components per node: 1, 2 (x, r) or 3
  std::size_t nodes() const;
  std::size_t elements() const;
  std::span<const double> displacements() const; // m, components() per node
  std::span<const double> velocities() const;    // m/s, at time() - dt/2
  std::vector<double> positions() const;         // m, current x + u, 3 per node
  std::span<const double> nodal_masses() const;  // kg (0: frozen node)
  std::span<const ElasticDamageMaterial::State> states() const;
  std::span<const ErosionEvent> erosion_events() const;
  /// sigma_star per element (Pa) of a statistical specimen (physics.md 6.5); empty: uniform.
  std::span<const double> strengths() const;
  std::size_t eroded_count() const; // removed elements, those inherited from earlier shots too
  const std::optional<CriticalZone>& first_critical_zone() const;
  /// Factor from the modelled part to the full body: 3d 2 per symmetry plane (4 for the
  /// 90-degree slice), else 1.
  double body_factor() const;
  double volume() const;                      // m^3, full body
  double element_volume(std::size_t e) const; // m^3 of the modelled part (axi: revolved)
  Vec3 centroid(std::size_t e) const;
  Sym6 stress(std::size_t e) const; // Pa, zero when eroded
  double sigma1(std::size_t e) const;

  /// Probe: ux uy uz sigma_xx sigma_yy sigma_zz sigma_xy sigma_tt sigma1 D at a point of the full
  /// body (3D symmetry and axisymmetric rotation applied); NaN outside. InputError: unknown field.
  double sample(std::string_view field, Vec3 x) const;
  SolidFields fields() const;

  double kinetic_energy() const; // J, full body, velocities estimated at time()
  double strain_energy() const;  // J, full body, at time()
  EnergyBalance energy_balance() const;
  PeakStress max_sigma1() const;  // over intact elements at time()
  PeakStress peak_sigma1() const; // running maximum over space and time
  /// The running maximum when the first element eroded (none before).
  const std::optional<PeakStress>& peak_sigma1_before_fracture() const;

  /// Initial conditions (components() per node): velocities (m/s; constrained components are
  /// zeroed) and displacements (m, taken as given; internal forces and stresses recomputed).
  void set_velocity(std::span<const double> v);
  void set_displacement(std::span<const double> u);
  /// The given elements fail now, as if their damage had reached D_c (pre-cracked bodies, tests):
  /// eroded by the next step, or released over the next steps when the release time is > 0.
  void fail(std::span<const std::uint32_t> elements);

  /// Many shots (physics.md 6.4): the damage state to carry over, and, before the first step of a
  /// model built from the same options, taking it: D kept (the stiffness degraded with it), the
  /// removed elements taken off (mass, wetted surface) without erosion events. InputError after
  /// a step or for another mesh.
  DamageHistory damage_history() const;
  void inherit_damage(const DamageHistory& history);

  /// Checkpoint (physics.md 6.6): everything that evolves (nodal fields, per-thread internal
  /// forces, element states, masses after erosion, wetted surface and loads, nonlocal window,
  /// energy ledger, peaks, erosion events) under `prefix`. Restoring needs a model built from
  /// the same options (and carried damage) and the same thread count.
  void save_state(core::StateArchive& archive, const std::string& prefix) const;
  void restore_state(const core::StateArchive& archive, const std::string& prefix);

  struct Impl; // implementation detail (solid_model_impl.hpp)

private:
  friend struct PartitionAccess; // the partitioned solid's layer (partitioned_solid.hpp)
  std::unique_ptr<Impl> impl_;
};

} // namespace shockfrac::solid
