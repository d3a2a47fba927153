// Internal: the data behind SolidModel (precomputed element operators, nodal arrays, surface).
#pragma once

#include "solid/force_assembly.hpp"
#include "solid/nonlocal_average.hpp"
#include "solid/solid_model.hpp"
#include "solid/tet4_block.hpp"

#include <limits>
#include <optional>

namespace shockfrac::solid {

/// Largest h |d| / C_L (volumetric strain per element transit) the bulk viscosity's quadratic
/// term may reach under the constant stable step; 0.01 is far beyond elastic strain rates.
constexpr double viscous_rate_allowance = 0.01;

/// Smaller meshes run on one thread: a fork/join costs more than their work.
constexpr std::size_t parallel_min_elements = 16384;

/// Per element, from set_up_elements: the squared highest angular frequency (1/s^2) and the
/// size (m).
struct ElementBounds {
  std::vector<double> omega2, size;
};

struct SolidModel::Impl {
  SolidOptions options;
  Mesh mesh;
  ElasticDamageMaterial material;
  int nc = 3; // components per node

  // Per element (only the vector of the mesh's type is filled).
  std::vector<std::array<double, 10>> tet_packed; // grad N_1..N_3 (grad N_0 = -sum) and volume
  std::vector<AxiTri3Geometry> tri;
  std::vector<double> bar_inv_length; // 1/m
  std::vector<double> element_mass;   // kg per element node (nodes_per_element per element)
  std::vector<double> element_volume; // m^3 of the modelled part
  // Bulk viscosity only: smallest altitude (m) and rho h omega_e / (2 K) (s/m), the damping
  // ratio of the element's highest mode per m/s of c1 C_L + c2 h |d| (K: bulk modulus).
  std::vector<double> element_size, viscous_xi_per_speed;
  std::vector<ElasticDamageMaterial::State> states;
  // Statistical specimens (physics.md 6.5): sigma_star per element (Pa); empty: uniform.
  std::vector<double> strength;
  double strength_min = 0.0; // Pa, the smallest threshold (the skip tests' bound)
  // Release of failed elements: 1 / release time (1/s) per element; empty: eroded at once.
  std::vector<double> release_rate;
  // Nonlocal damage (physics.md 6.1), updated once per window of passes: sigma_1 summed over the
  // window, and at its end the average of the window's mean (sigma_bar, -inf where no neighbour
  // exceeds sigma_star), whose damage over the window's dt is applied at the next pass.
  std::unique_ptr<NonlocalAverage> nonlocal;
  std::vector<double> sigma1_sum, sigma_bar;
  int window_passes = 0, window_length = 1;
  double window_dt = 0.0, pending_dt = 0.0; // s
  void finish_nonlocal_pass(double dt);

  // Per node / dof.
  std::vector<double> mass;          // kg per node
  std::vector<double> inv_mass;      // 1/kg per dof, 0 on constrained or frozen dofs
  std::vector<std::uint32_t> intact; // intact elements holding each node
  std::vector<double> u, v, fext;    // per dof
  std::vector<double> fint;          // internal force, assembled by its owners (force_assembly.hpp)
  ForceAssembly assembly;            // its owner-computes plan for the threads in use

  // Wetted surface and its load.
  std::vector<SurfaceFace> surface;
  std::vector<double> pressure;            // Pa per Gauss point
  std::uint64_t surface_version = 0;       // rebuilds of `surface`
  std::vector<std::uint32_t> surface_dofs; // the dofs the surface's loads write in fext
  std::optional<std::pair<std::string, double>> uniform; // last set_uniform_pressure

  double time = 0.0, dt_prev = 0.0, dt_last = 0.0;
  std::size_t steps = 0;
  double critical_dt = 0.0, h_min = 0.0;
  double viscous_xi = 0.0; // bulk-viscosity damping ratio allowed for the highest mode

  struct alignas(64) ThreadScratch {
    double viscous_xi = 0.0;
    std::vector<std::uint32_t> eroded;
    // Nonlocal tet4: stresses whose sigma_1 is computed a block at a time (principal_stress.hpp).
    StressBlock block{};
    std::array<std::uint32_t, max_principal_block> block_element{};
    std::array<double, max_principal_block> block_sigma1{};
    int block_size = 0;
    Tet4Block tet4; // tet4 stresses and forces, tet4_lanes elements at a time
  };
  std::vector<ThreadScratch> scratch;
  // Ordered sums: each pass leaves one partial per block of elements (ForceAssembly::block) or of
  // dofs (node_block), and the blocks are added in order after it: the same bits on any thread
  // count. Elements: E_s, E_d, E_q of the pass (physics.md 6.2) and its largest sigma_1.
  struct ElementSums {
    double energy = 0.0, released = 0.0, viscous_work = 0.0;
    double s1max = -std::numeric_limits<double>::infinity();
    std::uint32_t s1element = 0;
  };
  // Nodes (physics.md 6.2): f_ext . v^(n-1/2), f_ext . v^(n+1/2), v M v and F . v at v^(n+1/2).
  struct NodeSums {
    double ev0 = 0.0, ev1 = 0.0, mvv = 0.0, fv = 0.0;
  };
  static constexpr std::size_t node_block = 2048;
  std::vector<ElementSums> element_sums;
  std::vector<NodeSums> node_sums;
  double strain_energy = 0.0; // modelled part, at `time`
  PeakStress current{}, peak{};
  std::optional<PeakStress> peak_before_fracture; // peak when the first element eroded
  std::vector<ErosionEvent> events;
  std::size_t inherited_removed = 0;         // elements a previous shot removed (physics.md 6.4)
  std::optional<CriticalZone> critical_zone; // at the first erosion

  // Energy budget (physics.md 6.2), modelled part. Totals are at the budget level (the level
  // before `time`); the *_new increments of the last element pass belong to the next level.
  struct EnergyLedger {
    double work = 0.0, work_ahead = 0.0; // W_in; f_ext^n . dt_n v^(n+1/2) / 2 of the next level
    double kinetic = 0.0, strain = 0.0;  // E_k, E_s
    double damage = 0.0, eroded = 0.0, viscous = 0.0;
    double damage_new = 0.0, eroded_new = 0.0, viscous_new = 0.0;
    double initial = 0.0, work_max = 0.0, residual_max = 0.0;
  } ledger;
  // A rank's piece of a partitioned solid (partitioned_solid.hpp): 1 per element it owns, the
  // only ones its energy sums count (E_s, E_d, E_q, E_er); empty: every element (one rank).
  std::vector<std::uint8_t> counted;
  bool counts(std::size_t e) const { return counted.empty() || counted[e]; }
  std::vector<double> stiffness_k; // stiffness factor of each element's last pass (damage on)
  std::vector<double> viscous_q;   // Pa, bulk-viscosity pressure of each element's last pass
  std::unique_ptr<PointLocator> locator;

  // Construction, in this order (solid_model_setup.cpp): element operators, element masses and
  // volumes, states; bulk viscosity (if on); nodal masses and constraints; the nonlocal average.
  ElementBounds set_up_elements();
  void set_up_bulk_viscosity(ElementBounds bounds);
  void set_up_nodal_masses();
  void set_up_nonlocal(); // after critical_dt

  void set_threads(int n);
  double internal_force(std::size_t dof) const;
  /// J, without the body factor: (1/2) m v^2 of one dof, v estimated at time (kinetic_energy()).
  double dof_kinetic_energy(std::size_t dof) const;
  Sym6 element_strain(std::size_t e, std::span<const double> x) const; // of a nodal field
  Sym6 element_stress(std::size_t e) const;
  /// J: (1/2) eps : C0 : (eps - dt eps(v)) times the volume (dt = 0: the strain energy at D = 0).
  double undamaged_energy(std::size_t e, double dt) const;
  std::array<double, 12> tet_gradients(std::size_t e) const;
  Vec3 centroid(std::size_t e) const;
  void rebuild_surface();
  void set_surface(std::vector<SurfaceFace> faces); // keeps the surviving faces' pressures
  void index_surface(); // after `surface` changed: its version and surface_dofs
  void assemble_external_force();
  void apply_uniform(std::string_view tag, double p);
  void element_pass(double dt); // internal force, energy, sigma_1, damage at u(time)
  void node_pass(double dt, double dt_mid);
  StepReport advance_elements(double dt); // after node_pass: time, element_pass, erosions
  StepReport advance(double dt);          // node_pass and advance_elements in one parallel region
  // The parts of the passes: serial set-up, the share of thread t of a team inside a parallel
  // region, serial finish (the ordered sums).
  void start_element_pass();
  void element_share(double dt, int t, int team); // ends with a barrier when several ranges
  void finish_element_pass(double dt);
  void node_share(double dt, double dt_mid, int t, int team);
  void finish_node_pass(double dt, double dt_before);
  StepReport finish_step();
  void process_erosions();
  void remove_elements(std::vector<std::uint32_t> elements); // mass, events, lists, surface
  void detach(std::uint32_t e); // its mass off its nodes (frozen when none is left), nonlocal lists
  void close_ledger();          // after a step: initial energy, running maxima
  // Gone for the next shot (physics.md 6.4: DamageHistory): eroded, or failed and still releasing.
  bool removed(std::size_t e) const { return states[e].eroded || material.failed(states[e]); }
  // Dangling elements (docs/model.md 5.3): left by erosion with no intact face neighbour (held
  // by edges or corners only), or with one and a corner no other intact element holds; they fail.
  bool erode_dangling = false;
  bool dangling(std::size_t e) const;
  void fail_dangling_neighbours(std::uint32_t eroded);
  CriticalZone near_critical_zone() const;
};

/// The partitioned solid's access to a model's data (partitioned_solid.cpp, partition_output.cpp).
struct PartitionAccess {
  static SolidModel::Impl& of(SolidModel& s) { return *s.impl_; }
  static const SolidModel::Impl& of(const SolidModel& s) { return *s.impl_; }
};

} // namespace shockfrac::solid
