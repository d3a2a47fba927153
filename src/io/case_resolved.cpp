// The resolved case: every parameter a run used, as YAML in SI units, loadable again.
#include "core/units.hpp"
#include "io/case.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace shockfrac::io {
namespace {

namespace dim = core::dim;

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
    n["interpolation"] = w.interpolation == waveform::Interpolation::spline ? "spline" : "linear";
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

YAML::Node primitive_node(const fluid::PrimitiveOptions& s) {
  YAML::Node n;
  n["rho"] = with_unit(s.rho, dim::density);
  n["u"] = with_unit(s.u, dim::velocity);
  n["p"] = with_unit(s.p, dim::pressure);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

const char* name_of(fluid::FluxScheme f) {
  return f == fluid::FluxScheme::hllc ? "hllc" : f == fluid::FluxScheme::exact ? "exact" : "roe";
}
const char* name_of(fluid::Limiter l) {
  switch (l) {
  case fluid::Limiter::none:
    return "none";
  case fluid::Limiter::minmod:
    return "minmod";
  case fluid::Limiter::van_leer:
    return "van_leer";
  case fluid::Limiter::mc:
    return "mc";
  case fluid::Limiter::superbee:
    return "superbee";
  case fluid::Limiter::mp5:
    return "mp5";
  }
  return "?";
}
const char* name_of(fluid::InitialType t) {
  return t == fluid::InitialType::ambient   ? "ambient"
         : t == fluid::InitialType::riemann ? "riemann"
                                            : "incident_shock";
}

YAML::Node fluid_node(const fluid::FluidOptions& f) {
  YAML::Node n;
  n["eos"]["gamma"] = exact(f.eos.gamma);
  n["eos"]["p_inf"] = with_unit(f.eos.p_inf, dim::pressure);
  n["ambient"]["rho"] = with_unit(f.ambient.rho, dim::density);
  n["ambient"]["p"] = with_unit(f.ambient.p, dim::pressure);
  n["cavitation"]["model"] = f.cavitation.model == fluid::CavitationModel::none ? "none" : "cutoff";
  n["cavitation"]["p_min"] = with_unit(f.cavitation.p_min, dim::pressure);
  n["grid"]["min"] = list(f.grid.min, dim::length);
  n["grid"]["max"] = list(f.grid.max, dim::length);
  n["grid"]["h"] = with_unit(f.grid.h, dim::length);
  if (f.grid.refine) {
    n["grid"]["refine"]["min"] = list(f.grid.refine_min, dim::length);
    n["grid"]["refine"]["max"] = list(f.grid.refine_max, dim::length);
  }
  n["grid"]["stretch"] = exact(f.grid.stretch);
  n["scheme"]["flux"] = name_of(f.scheme.flux);
  n["scheme"]["limiter"] = name_of(f.scheme.limiter);
  n["scheme"]["integrator"] = f.scheme.integrator == fluid::Integrator::rk4 ? "rk4" : "ssprk3";
  n["boundary"]["far_field"] =
      f.boundary.far_field == fluid::FarField::non_reflecting ? "non_reflecting" : "outflow";
  if (f.boundary.sides[3])
    n["boundary"]["lateral"] =
        *f.boundary.sides[3] == fluid::SideCondition::outflow ? "outflow" : "non_reflecting";
  n["initial"]["type"] = name_of(f.initial.type);
  if (f.initial.type == fluid::InitialType::riemann) {
    n["initial"]["x0"] = with_unit(f.initial.x0, dim::length);
    n["initial"]["left"] = primitive_node(f.initial.left);
    n["initial"]["right"] = primitive_node(f.initial.right);
  }
  return n;
}

YAML::Node solid_node(const solid::SolidOptions& s) {
  YAML::Node n;
  n["body"]["shape"] = s.body.shape == solid::BodyShape::cylinder ? "cylinder" : "gmsh";
  n["body"]["length"] = with_unit(s.body.length, dim::length);
  n["body"]["diameter"] = with_unit(s.body.diameter, dim::length);
  if (s.body.shape == solid::BodyShape::gmsh) n["body"]["file"] = s.body.file;
  n["h"] = with_unit(s.h, dim::length);
  n["element"] = s.element == solid::AxisymmetricElement::tri3 ? "tri3" : "quad4";
  n["material"]["E"] = with_unit(s.material.E, dim::pressure);
  n["material"]["nu"] = exact(s.material.nu);
  n["material"]["rho"] = with_unit(s.material.rho, dim::density);
  n["damage"]["model"] = s.damage.model == solid::DamageModel::none ? "none" : "tuler_butcher";
  if (const auto& sc = s.damage.scatter; sc.scattered()) {
    auto st = n["damage"]["sigma_star"];
    st["distribution"] = "weibull";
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
  n["damage"]["regularization"]["type"] =
      reg.type == solid::Regularization::local ? "local" : "nonlocal";
  n["damage"]["regularization"]["length"] = with_unit(reg.length, dim::length);
  n["damage"]["regularization"]["update_interval"] = with_unit(reg.update_interval, dim::time);
  n["bulk_viscosity"]["linear"] = exact(s.bulk_viscosity.linear);
  n["bulk_viscosity"]["quadratic"] = exact(s.bulk_viscosity.quadratic);
  if (s.load.type == solid::LoadType::surface_pressure) {
    n["load"]["type"] = "surface_pressure";
    n["load"]["faces"] = s.load.faces;
    n["load"]["waveform"] = waveform_node(s.load.waveform);
  } else {
    n["load"]["type"] = "none";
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
  return n;
}

} // namespace

std::string resolved_case_yaml(const CaseOptions& c) {
  YAML::Node root;
  root["name"] = c.name;
  root["geometry"] = std::string(to_string(c.geometry));
  root["time"]["end"] = with_unit(c.time.end, dim::time);
  root["time"]["cfl"] = exact(c.time.cfl);
  if (c.time.dt > 0.0) root["time"]["dt"] = with_unit(c.time.dt, dim::time);
  if (c.has_fluid) root["fluid"] = fluid_node(c.fluid);
  if (c.solid) root["solid"] = solid_node(*c.solid);
  if (c.shock) {
    root["shock"]["waveform"] = waveform_node(c.shock->waveform);
    root["shock"]["front"] = with_unit(c.shock->front, dim::length);
    root["shock"]["radial_profile"] =
        c.shock->radial_profile == waveform::RadialProfile::none ? "none" : "lithotripter_focal";
    root["shock"]["incident_velocity"] =
        c.shock->incident_velocity == waveform::IncidentVelocity::simple_wave ? "simple_wave"
                                                                              : "linear";
  }
  if (c.solid && c.has_fluid) {
    root["coupling"]["flux"] =
        c.coupling.flux == InterfaceFlux::first_order ? "first_order" : "second_order";
    root["coupling"]["research_fraction"] = exact(c.coupling.research_fraction);
    root["coupling"]["min_gap_cells"] = c.coupling.min_gap_cells;
  }
  root["shots"]["count"] = c.shots.count;
  root["shots"]["stop_at_fracture"] = c.shots.stop_at_fracture;
  root["output"] = output_node(c.output);
  YAML::Emitter out;
  out << root;
  return std::string("# shockfrac resolved case: every parameter used, SI units\n") + out.c_str() +
         "\n";
}

} // namespace shockfrac::io
