// The resolved case: every parameter a run used, as YAML with units, loadable again.
#include "core/units.hpp"
#include "io/case.hpp"
#include "io/enum_names.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace shockfrac::io {
namespace {

namespace dim = core::dim;

// The case-file name of an enum value, from io/enum_names.hpp.
template <class E, std::size_t N>
const char* name(const std::pair<const char*, E> (&table)[N], E value) {
  return detail::name_of(detail::NameTable<E>(table), value);
}

// Shortest text that reads back to the same double.
std::string exact(double v) {
  return fmt::format("{}", v);
}
std::string with_unit(double v, core::Dimension d) {
  return core::format_quantity(v, d);
}

YAML::Node list(const std::vector<double>& values, core::Dimension d) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (double v : values) n.push_back(with_unit(v, d));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node waveform_node(const waveform::WaveformSpec& w) {
  YAML::Node n;
  if (!w.preset.empty()) {
    n["preset"] = w.preset;
  } else if (!w.trace.empty()) {
    n["trace"] = w.trace;
    n["interpolation"] = name(detail::interpolation_names, w.interpolation);
    if (!w.trace_time_unit.empty()) n["time_unit"] = w.trace_time_unit;
    if (!w.trace_pressure_unit.empty()) n["pressure_unit"] = w.trace_pressure_unit;
    if (w.onset_auto) n["onset"] = "auto";
    if (w.onset_time) n["onset"] = with_unit(*w.onset_time, dim::time);
  } else {
    n["model"] = "eq22";
    n["alpha"] = exact(w.alpha);
    n["beta"] = exact(w.beta);
    n["t1"] = exact(w.t1);
    n["duration"] = with_unit(w.duration, dim::time);
    n["p_max"] = with_unit(w.p_max, dim::pressure);
  }
  n["scale"] = exact(w.scale);
  n["truncate_tensile"] = w.truncate_tensile;
  return n;
}

YAML::Node primitive_node(const State1D& s) {
  YAML::Node n;
  n["rho"] = with_unit(s.rho, dim::density);
  n["u"] = with_unit(s.u, dim::velocity);
  n["p"] = with_unit(s.p, dim::pressure);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node fluid_node(const fluid::FluidOptions& f) {
  YAML::Node n;
  n["eos"]["gamma"] = exact(f.eos.gamma);
  n["eos"]["p_inf"] = with_unit(f.eos.p_inf, dim::pressure);
  n["ambient"]["rho"] = with_unit(f.ambient.rho, dim::density);
  n["ambient"]["p"] = with_unit(f.ambient.p, dim::pressure);
  n["cavitation"]["model"] = name(detail::cavitation_model_names, f.cavitation.model);
  n["cavitation"]["p_min"] = with_unit(f.cavitation.p_min, dim::pressure);
  n["grid"]["min"] = list(f.grid.min, dim::length);
  n["grid"]["max"] = list(f.grid.max, dim::length);
  n["grid"]["h"] = with_unit(f.grid.h, dim::length);
  if (f.grid.refine) {
    n["grid"]["refine"]["min"] = list(f.grid.refine_min, dim::length);
    n["grid"]["refine"]["max"] = list(f.grid.refine_max, dim::length);
  }
  n["grid"]["stretch"] = exact(f.grid.stretch);
  if (f.geometry == Geometry::three_d) {
    YAML::Node planes(YAML::NodeType::Sequence);
    if (f.grid.symmetry.y) planes.push_back("y");
    if (f.grid.symmetry.z) planes.push_back("z");
    planes.SetStyle(YAML::EmitterStyle::Flow);
    n["grid"]["symmetry"] = planes;
  }
  n["scheme"]["flux"] = name(detail::flux_scheme_names, f.scheme.flux);
  n["scheme"]["limiter"] = name(detail::limiter_names, f.scheme.limiter);
  n["scheme"]["integrator"] = name(detail::integrator_names, f.scheme.integrator);
  n["boundary"]["far_field"] = name(detail::far_field_names, f.boundary.far_field);
  if (f.boundary.sides[3])
    n["boundary"]["lateral"] = name(detail::lateral_side_names, *f.boundary.sides[3]);
  n["initial"]["type"] = name(detail::initial_type_names, f.initial.type);
  if (f.initial.type == fluid::InitialType::riemann) {
    n["initial"]["x0"] = with_unit(f.initial.x0, dim::length);
    n["initial"]["left"] = primitive_node(f.initial.left);
    n["initial"]["right"] = primitive_node(f.initial.right);
  }
  return n;
}

YAML::Node solid_node(const solid::SolidOptions& s, const LoadOptions& load) {
  YAML::Node n;
  n["body"]["shape"] = name(detail::body_shape_names, s.body.shape);
  n["body"]["length"] = with_unit(s.body.length, dim::length);
  n["body"]["diameter"] = with_unit(s.body.diameter, dim::length);
  if (s.body.shape == solid::BodyShape::gmsh) n["body"]["file"] = s.body.file;
  if (s.body.placed()) {
    const auto& o = s.body.offset;
    n["body"]["offset"] = list({o[0], o[1], o[2]}, dim::length);
    const auto& a = s.body.rotate.axis;
    n["body"]["rotate"]["axis"] = list({a[0], a[1], a[2]}, dim::none);
    n["body"]["rotate"]["angle"] = exact(s.body.rotate.angle);
  }
  n["h"] = with_unit(s.h, dim::length);
  n["element"] = name(detail::element_names, s.element);
  n["material"]["E"] = with_unit(s.material.E, dim::pressure);
  n["material"]["nu"] = exact(s.material.nu);
  n["material"]["rho"] = with_unit(s.material.rho, dim::density);
  n["damage"]["model"] = name(detail::damage_model_names, s.damage.model);
  if (const auto& sc = s.damage.scatter; sc.scattered()) {
    auto st = n["damage"]["sigma_star"];
    st["distribution"] = name(detail::strength_distribution_names, sc.distribution);
    st["median"] = with_unit(s.damage.sigma_star, dim::pressure);
    st["modulus"] = exact(sc.modulus);
    st["correlation_length"] = with_unit(sc.correlation_length, dim::length);
    st["seed"] = sc.seed;
  } else {
    n["damage"]["sigma_star"] = with_unit(s.damage.sigma_star, dim::pressure);
  }
  n["damage"]["s"] = exact(s.damage.s);
  n["damage"]["alpha"] = exact(s.damage.alpha);
  n["damage"]["D_c"] = exact(s.damage.D_c);
  n["damage"]["erode_dangling"] = solid::erode_dangling(s);                   // auto resolved
  n["damage"]["release_time"] = with_unit(solid::release_time(s), dim::time); // auto resolved
  const auto& reg = s.damage.regularization;
  n["damage"]["regularization"]["type"] = name(detail::regularization_names, reg.type);
  n["damage"]["regularization"]["length"] = with_unit(reg.length, dim::length);
  n["damage"]["regularization"]["update_interval"] = with_unit(reg.update_interval, dim::time);
  n["bulk_viscosity"]["linear"] = exact(s.bulk_viscosity.linear);
  n["bulk_viscosity"]["quadratic"] = exact(s.bulk_viscosity.quadratic);
  n["load"]["type"] = name(detail::load_type_names, load.type);
  if (load.type == LoadType::surface_pressure) {
    n["load"]["faces"] = load.faces;
    n["load"]["waveform"] = waveform_node(load.waveform);
  }
  n["dt_safety"] = exact(s.dt_safety);
  n["fracture_elements"] = s.fracture_elements;
  n["surface_energy"] = with_unit(s.surface_energy, dim::surface_energy);
  return n;
}

YAML::Node output_node(const OutputOptions& o) {
  YAML::Node n;
  n["dir"] = o.dir;
  n["every"] = with_unit(o.every, dim::time);
  if (!o.at.empty()) n["at"] = list(o.at, dim::time);
  n["history_every"] = with_unit(o.history_every, dim::time);
  n["history_memory"] = o.history_memory;
  if (o.fields.empty()) {
    n["fields"] = "all";
  } else {
    YAML::Node fields(YAML::NodeType::Sequence);
    for (const auto& f : o.fields) fields.push_back(f);
    fields.SetStyle(YAML::EmitterStyle::Flow);
    n["fields"] = fields;
  }
  for (const auto& p : o.probes) {
    YAML::Node probe;
    probe["name"] = p.name;
    probe["from"] = list(p.from, dim::length);
    probe["to"] = list(p.to, dim::length);
    probe["n"] = p.n;
    YAML::Node fields(YAML::NodeType::Sequence);
    for (const auto& f : p.fields) fields.push_back(f);
    fields.SetStyle(YAML::EmitterStyle::Flow);
    probe["fields"] = fields;
    if (p.every > 0.0) probe["every"] = with_unit(p.every, dim::time);
    if (!p.at.empty()) probe["at"] = list(p.at, dim::time);
    n["probes"].push_back(probe);
  }
  n["checkpoint"]["every"] = with_unit(o.checkpoint.every, dim::time);
  n["checkpoint"]["wall"] = with_unit(o.checkpoint.wall, dim::time);
  return n;
}

} // namespace

std::string resolved_case_yaml(const CaseOptions& c) {
  YAML::Node root;
  root["name"] = c.name;
  root["geometry"] = name(detail::geometry_names, c.geometry);
  root["time"]["end"] = with_unit(c.time.end, dim::time);
  root["time"]["cfl"] = exact(c.fluid.cfl);
  if (c.time.dt > 0.0) root["time"]["dt"] = with_unit(c.time.dt, dim::time);
  if (c.has_fluid) root["fluid"] = fluid_node(c.fluid);
  if (c.solid) root["solid"] = solid_node(*c.solid, c.load);
  if (c.shock) {
    root["shock"]["waveform"] = waveform_node(c.shock->waveform);
    root["shock"]["front"] = with_unit(c.shock->front, dim::length);
    root["shock"]["radial_profile"] = name(detail::radial_profile_names, c.shock->radial_profile);
    root["shock"]["incident_velocity"] =
        name(detail::incident_velocity_names, c.shock->incident_velocity);
  }
  if (c.solid && c.has_fluid) {
    root["coupling"]["flux"] = name(detail::interface_order_names, c.coupling.order);
    root["coupling"]["research_fraction"] = exact(c.coupling.research_fraction);
    root["coupling"]["min_gap_cells"] = c.coupling.min_gap_cells;
    root["parallel"]["solid"] = name(detail::solid_ranks_names, c.solid_ranks());
  }
  root["shots"]["count"] = c.shots.count;
  root["shots"]["stop_at_fracture"] = c.shots.stop_at_fracture;
  root["output"] = output_node(c.output);
  YAML::Emitter out;
  out << root;
  return std::string("# shockfrac resolved case: every parameter used, with units\n") +
         out.c_str() + "\n";
}

} // namespace shockfrac::io
