// SolidModel construction (mesh, material, then the steps of solid_model_setup.cpp), loads,
// state access, probes and output views.
#include "solid/solid_model.hpp"

#include "core/error.hpp"
#include "solid/body_placement.hpp"
#include "solid/gmsh_io.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model_impl.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <omp.h>

namespace shockfrac::solid {

namespace {

Mesh build_mesh(const SolidOptions& o, Geometry g) {
  if (g == Geometry::axisymmetric && o.element == AxisymmetricElement::quad4)
    throw InputError("solid.element: quad4 is not implemented; use tri3");
  const SymmetryPlanes& planes = o.body.symmetry;
  Mesh m = o.body.shape == BodyShape::gmsh
               ? read_msh(o.body.file, g, o.h, planes)
               : cylinder_mesh(g, o.body.length, o.body.diameter, o.h, planes);
  place_body(m, o.body);
  check_symmetry_planes(m, planes, "solid.body");
  return m;
}

} // namespace

SolidModel::SolidModel(const SolidOptions& options, Geometry geometry)
    : SolidModel((validate(options), build_mesh(options, geometry)), options) {}

SolidModel::SolidModel(Mesh mesh, const SolidOptions& options) : impl_(std::make_unique<Impl>()) {
  validate(options);
  auto& m = *impl_;
  m.options = options;
  m.mesh = std::move(mesh);
  if (m.mesh.adjacency.empty()) build_adjacency(m.mesh);
  check_elements(m.mesh, "solid mesh");
  static_cast<ElasticMaterial&>(m.material) = options.material;
  m.material.damage = options.damage;
  m.material.damage_enabled = options.damage.model == DamageModel::tuler_butcher;
  m.material.degrade_stiffness = options.damage.degrade_stiffness;
  m.nc = solid::components(m.mesh.type);

  ElementBounds bounds = m.set_up_elements();
  m.critical_dt = 2.0 / std::sqrt(*std::max_element(bounds.omega2.begin(), bounds.omega2.end()));
  m.h_min = *std::min_element(bounds.size.begin(), bounds.size.end());
  m.erode_dangling = erode_dangling(options);
  const std::size_t ne = m.mesh.elements(), ndof = m.mesh.nodes.size() * m.nc;
  if (options.damage.scatter.scattered()) { // physics.md 6.5
    std::vector<Vec3> centroids(ne);
    for (std::size_t e = 0; e < ne; ++e) centroids[e] = m.centroid(e);
    m.strength = element_strengths(centroids, dimensions(m.mesh.geometry),
                                   options.damage.sigma_star, options.damage.scatter);
    m.strength_min = *std::min_element(m.strength.begin(), m.strength.end());
  }
  if (const double t_r = release_time(options); t_r > 0.0) m.release_rate.assign(ne, 1.0 / t_r);
  if (options.bulk_viscosity.enabled()) m.set_up_bulk_viscosity(std::move(bounds));
  if (m.material.damage_enabled) m.stiffness_k.assign(ne, 1.0); // physics.md 6.2: E_d
  m.set_up_nodal_masses();
  m.u.assign(ndof, 0.0);
  m.v.assign(ndof, 0.0);
  m.fext.assign(ndof, 0.0);
  if (m.material.damage_enabled && options.damage.regularization.type == Regularization::nonlocal)
    m.set_up_nonlocal();
  m.set_threads(omp_get_max_threads());
  m.rebuild_surface();
  m.element_pass(0.0);
  m.peak = m.current;
  m.locator = std::make_unique<PointLocator>(m.mesh);
}

SolidModel::~SolidModel() = default;
SolidModel::SolidModel(SolidModel&&) noexcept = default;
SolidModel& SolidModel::operator=(SolidModel&&) noexcept = default;

void SolidModel::Impl::set_threads(int n) {
  n = std::max(1, n);
  fint.resize(u.size(), 0.0);
  if (nonlocal) nonlocal->reserve_threads(n);
  scratch.resize(n);
  assembly = plan_force_assembly(mesh, mesh.elements() >= parallel_min_elements ? n : 1);
}

double SolidModel::Impl::internal_force(std::size_t d) const {
  return fint[d];
}

double SolidModel::Impl::dof_kinetic_energy(std::size_t d) const {
  const double vn = v[d] + 0.5 * dt_last * (fext[d] - internal_force(d)) * inv_mass[d];
  return 0.5 * mass[d / nc] * vn * vn;
}

Vec3 SolidModel::Impl::centroid(std::size_t e) const {
  const int npe = nodes_per_element(mesh.type);
  Vec3 c{0, 0, 0};
  for (int a = 0; a < npe; ++a)
    for (int k = 0; k < 3; ++k) c[k] += mesh.nodes[mesh.node(e, a)][k] / npe;
  return c;
}

std::array<double, 12> SolidModel::Impl::tet_gradients(std::size_t e) const {
  const auto& c = tet_packed[e];
  std::array<double, 12> g;
  for (int k = 0; k < 3; ++k) {
    g[3 + k] = c[k], g[6 + k] = c[3 + k], g[9 + k] = c[6 + k];
    g[k] = -(c[k] + c[3 + k] + c[6 + k]);
  }
  return g;
}

Sym6 SolidModel::Impl::element_strain(std::size_t e, std::span<const double> x) const {
  switch (mesh.type) {
  case ElementType::tet4: {
    std::array<double, 12> ue;
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c) ue[3 * a + c] = x[3 * mesh.node(e, a) + c];
    return tet4_strain(tet_gradients(e), ue);
  }
  case ElementType::tri3: {
    std::array<double, 6> ue;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 2; ++c) ue[2 * a + c] = x[2 * mesh.node(e, a) + c];
    return axi_tri3_strain(tri[e], ue);
  }
  case ElementType::bar2:
    return {(x[mesh.node(e, 1)] - x[mesh.node(e, 0)]) * bar_inv_length[e], 0, 0, 0, 0, 0};
  }
  return {};
}

Sym6 SolidModel::Impl::element_stress(std::size_t e) const {
  if (states[e].eroded) return {};
  const double k = material.stiffness_factor(states[e]);
  return hooke(element_strain(e, u), k * material.lambda0(), k * material.mu0());
}

double SolidModel::Impl::undamaged_energy(std::size_t e, double dt) const {
  const Sym6 eps = element_strain(e, u), rate = element_strain(e, v);
  const Sym6 s = hooke(eps, material.lambda0(), material.mu0());
  double w = 0.0;
  for (int i = 0; i < 6; ++i) w += (i < 3 ? 1.0 : 2.0) * s[i] * (eps[i] - dt * rate[i]);
  return 0.5 * element_volume[e] * w;
}

void SolidModel::Impl::rebuild_surface() {
  std::vector<std::uint8_t> eroded(states.size());
  for (std::size_t e = 0; e < states.size(); ++e) eroded[e] = states[e].eroded;
  set_surface(wetted_surface(mesh, eroded));
}

void SolidModel::Impl::set_surface(std::vector<SurfaceFace> faces) {
  std::vector<double> p(faces.empty() ? 0 : faces.back().first_gauss + faces.back().n_gauss, 0.0);
  if (!surface.empty()) {
    std::map<std::pair<std::uint32_t, std::uint8_t>, std::size_t> old;
    for (std::size_t i = 0; i < surface.size(); ++i)
      old[{surface[i].element, surface[i].local}] = i;
    for (const auto& f : faces)
      if (auto it = old.find({f.element, f.local}); it != old.end())
        for (int g = 0; g < f.n_gauss; ++g)
          p[f.first_gauss + g] = pressure[surface[it->second].first_gauss + g];
  }
  surface = std::move(faces);
  pressure = std::move(p);
  std::fill(fext.begin(), fext.end(), 0.0); // the old surface's dofs too
  index_surface();
  if (uniform) apply_uniform(uniform->first, uniform->second);
  assemble_external_force();
}

void SolidModel::Impl::index_surface() {
  ++surface_version;
  surface_dofs.clear();
  for (const auto& f : surface)
    for (int a = 0; a < f.n_nodes; ++a)
      for (int c = 0; c < nc; ++c) surface_dofs.push_back(f.nodes[a] * nc + c);
  std::sort(surface_dofs.begin(), surface_dofs.end());
  surface_dofs.erase(std::unique(surface_dofs.begin(), surface_dofs.end()), surface_dofs.end());
}

void SolidModel::Impl::assemble_external_force() {
  for (const auto d : surface_dofs) fext[d] = 0.0; // the only dofs a surface load writes
  add_pressure_forces(surface, pressure, nc, fext);
}

void SolidModel::Impl::apply_uniform(std::string_view tag, double p) {
  const auto t = parse_face_tag(tag);
  if (!t || !is_wetted(*t))
    throw InputError(fmt::format("solid.load.faces: '{}' is not a loadable face set; expected "
                                 "proximal, distal, lateral or wetted",
                                 tag));
  for (const auto& f : surface) {
    const double value = (*t == FaceTag::wetted || f.tag == *t) ? p : 0.0;
    for (int g = 0; g < f.n_gauss; ++g) pressure[f.first_gauss + g] = value;
  }
}

double SolidModel::critical_dt() const {
  return impl_->critical_dt;
}
double SolidModel::stable_dt() const {
  // Damping ratio xi of the highest mode: the central difference is stable for
  // omega dt <= 2 (sqrt(1 + xi^2) - xi).
  const double xi = impl_->viscous_xi;
  return impl_->options.dt_safety * impl_->critical_dt * (std::sqrt(1.0 + xi * xi) - xi);
}
double SolidModel::min_element_size() const {
  return impl_->h_min;
}
double SolidModel::time() const {
  return impl_->time;
}
std::size_t SolidModel::steps() const {
  return impl_->steps;
}

std::span<const SurfaceFace> SolidModel::wetted_faces() const {
  return impl_->surface;
}
std::uint64_t SolidModel::surface_version() const {
  return impl_->surface_version;
}
std::size_t SolidModel::gauss_points() const {
  return impl_->pressure.size();
}

void SolidModel::set_face_pressure(std::span<const double> p) {
  auto& m = *impl_;
  if (p.size() != m.pressure.size())
    throw InputError(fmt::format("solid: {} face pressures given for {} Gauss points", p.size(),
                                 m.pressure.size()));
  std::copy(p.begin(), p.end(), m.pressure.begin());
  m.uniform.reset();
  m.assemble_external_force();
}

void SolidModel::set_uniform_pressure(std::string_view face_tag, double p) {
  auto& m = *impl_;
  m.apply_uniform(face_tag, p);
  m.uniform = {std::string(face_tag), p};
  m.assemble_external_force();
}

void SolidModel::add_roller(std::string_view face_tag) {
  auto& m = *impl_;
  const auto tag = parse_face_tag(face_tag);
  if (!tag) throw InputError(fmt::format("solid: roller on unknown faces '{}'", face_tag));
  const int npf = nodes_per_face(m.mesh.type);
  for (const auto& f : m.mesh.faces) {
    if (f.tag != *tag) continue;
    const auto face = make_face(m.mesh, f.element, f.local, f.tag);
    int c = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(face.normal[k]) > std::abs(face.normal[c])) c = k;
    if (std::abs(std::abs(face.normal[c]) - 1.0) > 1e-9)
      throw InputError(
          fmt::format("solid: a roller needs axis-aligned faces; '{}' is not", face_tag));
    for (int a = 0; a < npf; ++a) {
      m.inv_mass[f.nodes[a] * m.nc + c] = 0.0;
      m.v[f.nodes[a] * m.nc + c] = 0.0;
    }
  }
}

std::span<const double> SolidModel::external_force() const {
  return impl_->fext;
}

std::vector<double> SolidModel::internal_force() const {
  std::vector<double> f(impl_->u.size());
  for (std::size_t d = 0; d < f.size(); ++d) f[d] = impl_->internal_force(d);
  return f;
}
Geometry SolidModel::geometry() const {
  return impl_->mesh.geometry;
}
const Mesh& SolidModel::mesh() const {
  return impl_->mesh;
}
const ElasticDamageMaterial& SolidModel::material() const {
  return impl_->material;
}
const SolidOptions& SolidModel::options() const {
  return impl_->options;
}
int SolidModel::components() const {
  return impl_->nc;
}
std::size_t SolidModel::nodes() const {
  return impl_->mesh.nodes.size();
}
std::size_t SolidModel::elements() const {
  return impl_->mesh.elements();
}
std::span<const double> SolidModel::displacements() const {
  return impl_->u;
}
std::span<const double> SolidModel::velocities() const {
  return impl_->v;
}
std::span<const double> SolidModel::nodal_masses() const {
  return impl_->mass;
}
std::span<const double> SolidModel::strengths() const {
  return impl_->strength;
}

std::span<const ElasticDamageMaterial::State> SolidModel::states() const {
  return impl_->states;
}
std::span<const ErosionEvent> SolidModel::erosion_events() const {
  return impl_->events;
}
const std::optional<CriticalZone>& SolidModel::first_critical_zone() const {
  return impl_->critical_zone;
}
std::size_t SolidModel::eroded_count() const {
  return impl_->inherited_removed + impl_->events.size();
}
double SolidModel::body_factor() const {
  return geometry() == Geometry::three_d ? impl_->mesh.symmetry.factor() : 1.0;
}
double SolidModel::element_volume(std::size_t e) const {
  return impl_->element_volume[e];
}
Vec3 SolidModel::centroid(std::size_t e) const {
  return impl_->centroid(e);
}
Sym6 SolidModel::stress(std::size_t e) const {
  return impl_->element_stress(e);
}
PeakStress SolidModel::max_sigma1() const {
  return impl_->current;
}
PeakStress SolidModel::peak_sigma1() const {
  return impl_->peak;
}
const std::optional<PeakStress>& SolidModel::peak_sigma1_before_fracture() const {
  return impl_->peak_before_fracture;
}
double SolidModel::strain_energy() const {
  return body_factor() * impl_->strain_energy;
}

double SolidModel::sigma1(std::size_t e) const {
  const Sym6 s = impl_->element_stress(e);
  switch (impl_->mesh.type) {
  case ElementType::tet4:
    return max_principal(s);
  case ElementType::tri3:
    return max_principal_axi(s);
  case ElementType::bar2:
    return std::max(s[0], s[1]);
  }
  return 0.0;
}

double SolidModel::volume() const {
  double v = 0.0;
  for (double x : impl_->element_volume) v += x;
  return body_factor() * v;
}

std::vector<double> SolidModel::positions() const {
  const auto& m = *impl_;
  std::vector<double> x(3 * nodes());
  for (std::size_t i = 0; i < nodes(); ++i)
    for (int k = 0; k < 3; ++k)
      x[3 * i + k] = m.mesh.nodes[i][k] + (k < m.nc ? m.u[i * m.nc + k] : 0.0);
  return x;
}

double SolidModel::kinetic_energy() const {
  const auto& m = *impl_;
  double ke = 0.0;
  for (std::size_t d = 0; d < m.u.size(); ++d) ke += m.dof_kinetic_energy(d);
  return body_factor() * ke;
}

void SolidModel::set_velocity(std::span<const double> v) {
  auto& m = *impl_;
  if (v.size() != m.v.size())
    throw InputError(fmt::format("solid: {} velocities given for {} dofs", v.size(), m.v.size()));
  for (std::size_t d = 0; d < v.size(); ++d) m.v[d] = m.inv_mass[d] != 0.0 ? v[d] : 0.0;
}

void SolidModel::set_displacement(std::span<const double> u) {
  auto& m = *impl_;
  if (u.size() != m.u.size())
    throw InputError(
        fmt::format("solid: {} displacements given for {} dofs", u.size(), m.u.size()));
  std::copy(u.begin(), u.end(), m.u.begin());
  std::fill(m.fint.begin(), m.fint.end(), 0.0);
  m.element_pass(0.0);
}

} // namespace shockfrac::solid
