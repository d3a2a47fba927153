// The case schema: YAML blocks -> the option structs of each module, defaults from physics.md.
#include "io/case.hpp"

#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/enum_names.hpp"
#include "waveform/presets.hpp"
#include "waveform/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace shockfrac::io {
namespace {

using detail::MapReader;
using namespace detail; // the enum name tables
namespace dim = core::dim;

// ---- --set overrides -------------------------------------------------------------------------

// A --set path (a trace, a mesh) is typed relative to the current folder, not the case file's.
void from_current_folder(YAML::Node& value) {
  if (value.IsScalar()) {
    if (const std::filesystem::path p(value.Scalar()); p.is_relative())
      value = std::filesystem::absolute(p).lexically_normal().string();
    return;
  }
  if (!value.IsMap()) return;
  for (auto item : value) {
    const std::string key = item.first.Scalar();
    YAML::Node child = item.second; // a handle: assigning a scalar to it edits the map
    if (key == "trace" || key == "file" || child.IsMap()) from_current_folder(child);
  }
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set '{}': expected key.path=value", assignment));
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("--set '{}': the value is not valid YAML: {}", assignment, e.msg));
  }
  std::vector<std::string> keys;
  std::stringstream parts(path);
  for (std::string key; std::getline(parts, key, '.');) {
    if (key.empty())
      throw InputError(fmt::format("--set '{}': empty key in '{}'", assignment, path));
    keys.push_back(key);
  }
  // yaml-cpp nodes are handles: walk down by re-assigning a handle to each child map.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node parent = chain.back();
    if (!parent[keys[i]] || !parent[keys[i]].IsMap())
      parent[keys[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(parent[keys[i]]);
  }
  if (keys.back() == "trace" || keys.back() == "file" || value.IsMap()) from_current_folder(value);
  chain.back()[keys.back()] = value;
}

// A module's validate(), its OptionError located in the file (design.md rule 5).
template <class Check>
void checked(const MapReader& top, Check check) {
  try {
    check();
  } catch (const OptionError& e) {
    top.fail_at_path(e.key(), e.message());
  }
}

// ---- module blocks ---------------------------------------------------------------------------

// A trace's onset (waveform/onset.hpp: `auto` or a time), then the trace read once to refuse a
// bad file (no units, bad rows, an onset outside it) at its key.
void read_trace_onset(MapReader& m, waveform::WaveformSpec& w) {
  if (m.has("onset")) {
    if (w.trace.empty()) m.fail("onset", "only a trace has an onset: give waveform.trace");
    const std::string text = m.text("onset", "");
    try {
      if (text == "auto")
        w.onset_auto = true;
      else
        w.onset_time = m.quantity("onset", dim::time, 0.0);
    } catch (const InputError&) {
      m.fail("onset",
             fmt::format("expected auto or a time of the trace (e.g. 1.2 us), got '{}'", text));
    }
  }
  if (w.trace.empty()) return;
  try {
    waveform::read_trace_csv(w.trace, {w.trace_time_unit, w.trace_pressure_unit});
  } catch (const InputError& e) {
    m.fail("trace", e.what());
  }
  try {
    waveform::load_trace(w);
  } catch (const InputError& e) {
    m.fail("onset", e.what());
  }
}

waveform::WaveformSpec read_waveform(MapReader m, const std::filesystem::path& base_dir) {
  waveform::WaveformSpec w;
  const bool has_preset = m.has("preset"), has_trace = m.has("trace");
  const bool has_model = m.has("model") || m.has("alpha") || m.has("beta") || m.has("t1") ||
                         m.has("duration") || m.has("p_max");
  if (int(has_preset) + int(has_trace) + int(has_model) > 1)
    m.fail("", "give one source: preset, trace, or the Eq. 22 parameters (model: eq22)");
  w.preset = m.text("preset", "");
  if (!w.preset.empty() && !waveform::preset_spec(w.preset)) {
    const auto& names = waveform::preset_names();
    const std::string guess = closest_key(w.preset, names);
    m.fail("preset", fmt::format("unknown preset '{}'{}; known: {}", w.preset,
                                 guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                                 fmt::join(names, ", ")));
  }
  w.trace = m.text("trace", "");
  if (!w.trace.empty() && std::filesystem::path(w.trace).is_relative() && !base_dir.empty())
    w.trace = (base_dir / w.trace).lexically_normal().string();
  if (!w.trace.empty() && !detail::is_file(w.trace))
    m.fail("trace", fmt::format("no trace file '{}'", w.trace));
  w.trace_time_unit = m.choice<std::string>(
      "time_unit", {{"s", "s"}, {"ms", "ms"}, {"us", "us"}, {"ns", "ns"}}, w.trace_time_unit);
  w.trace_pressure_unit = m.choice<std::string>(
      "pressure_unit", {{"Pa", "Pa"}, {"kPa", "kPa"}, {"MPa", "MPa"}, {"bar", "bar"}},
      w.trace_pressure_unit);
  read_trace_onset(m, w);
  if (m.text("model", "eq22") != "eq22") m.fail("model", "expected 'eq22' (the only model)");
  w.interpolation = m.choice(
      "interpolation", NameTable<waveform::Interpolation>(interpolation_names), w.interpolation);
  w.alpha = m.number("alpha", w.alpha);
  w.beta = m.number("beta", w.beta);
  w.t1 = m.number("t1", w.t1);
  w.duration = m.quantity("duration", dim::time, w.duration);
  w.p_max = m.quantity("p_max", dim::pressure, w.p_max);
  w.scale = m.number("scale", w.scale);
  w.truncate_tensile = m.boolean("truncate_tensile", w.truncate_tensile);
  checked(m, [&] { waveform::validate(w); });
  m.refuse_unknown_keys();
  return w;
}

fluid::ShockOptions read_shock(MapReader m, const std::filesystem::path& base_dir) {
  fluid::ShockOptions s;
  s.waveform = read_waveform(m.map("waveform"), base_dir);
  s.front = m.quantity("front", dim::length, s.front);
  s.radial_profile = m.choice(
      "radial_profile", NameTable<waveform::RadialProfile>(radial_profile_names), s.radial_profile);
  s.incident_velocity =
      m.choice("incident_velocity", NameTable<waveform::IncidentVelocity>(incident_velocity_names),
               s.incident_velocity);
  m.refuse_unknown_keys();
  return s;
}

// The validation case's grid (issue 2 example), per geometry: x, then r (or y, z).
fluid::GridOptions default_grid(Geometry g) {
  fluid::GridOptions grid;
  const int n = dimensions(g);
  const std::vector<double> lo{-20e-3, 0.0, 0.0}, hi{16e-3, 12e-3, 12e-3};
  const std::vector<double> rlo{-18e-3, 0.0, 0.0}, rhi{11.5e-3, 5.5e-3, 5.5e-3};
  grid.min.assign(lo.begin(), lo.begin() + n);
  grid.max.assign(hi.begin(), hi.begin() + n);
  grid.refine = true;
  grid.refine_min.assign(rlo.begin(), rlo.begin() + n);
  grid.refine_max.assign(rhi.begin(), rhi.begin() + n);
  return grid;
}

// fluid.grid.symmetry: the 3D symmetry planes, a list of y and z (each at most once).
SymmetryPlanes read_symmetry(MapReader& m, Geometry g) {
  const auto names = m.texts("symmetry", {});
  if (g != Geometry::three_d)
    m.fail("symmetry", fmt::format("only the 3d geometry has symmetry planes to choose; {} has "
                                   "its own (the axis)",
                                   to_string(g)));
  SymmetryPlanes s{false, false};
  for (const auto& n : names) {
    bool& plane = n == "y" ? s.y : s.z;
    if ((n != "y" && n != "z") || plane)
      m.fail("symmetry", fmt::format("got '{}', expected a list of the planes y and z, each at "
                                     "most once: [y, z] (the 90-degree slice), [z] (the half "
                                     "domain z >= 0) or [] (the full domain)",
                                     n));
    plane = true;
  }
  return s;
}

// The grid as given; fluid::validate_grid checks it.
fluid::GridOptions read_grid(MapReader m, Geometry g) {
  fluid::GridOptions grid = default_grid(g);
  if (m.has("symmetry")) grid.symmetry = read_symmetry(m, g);
  for (int a = 1; g == Geometry::three_d && a < 3; ++a)
    if (!lower_side_is_symmetry(g, grid.symmetry, a)) // the default box across the axis
      grid.min[a] = -grid.max[a], grid.refine_min[a] = -grid.refine_max[a];
  const bool custom = m.has("min") || m.has("max");
  grid.min = m.quantities("min", dim::length, grid.min);
  grid.max = m.quantities("max", dim::length, grid.max);
  grid.h = m.quantity("h", dim::length, grid.h);
  grid.stretch = m.number("stretch", grid.stretch);
  MapReader refine = m.map("refine");
  if (m.has("refine")) {
    grid.refine = true;
    grid.refine_min = refine.quantities("min", dim::length, grid.min);
    grid.refine_max = refine.quantities("max", dim::length, grid.max);
    refine.refuse_unknown_keys();
  } else if (custom) {
    grid.refine = false;
  }
  m.refuse_unknown_keys();
  return grid;
}

State1D read_primitive(MapReader m, State1D s) {
  s.rho = m.quantity("rho", dim::density, s.rho);
  s.u = m.quantity("u", dim::velocity, s.u);
  s.p = m.quantity("p", dim::pressure, s.p);
  m.refuse_unknown_keys();
  return s;
}

fluid::FluidOptions read_fluid(MapReader m, Geometry g, bool has_shock) {
  fluid::FluidOptions f;
  f.geometry = g;
  MapReader eos = m.map("eos");
  f.eos.gamma = eos.number("gamma", f.eos.gamma);
  f.eos.p_inf = eos.quantity("p_inf", dim::pressure, f.eos.p_inf);
  eos.refuse_unknown_keys();
  MapReader ambient = m.map("ambient");
  f.ambient.rho = ambient.quantity("rho", dim::density, f.ambient.rho);
  f.ambient.p = ambient.quantity("p", dim::pressure, f.ambient.p);
  ambient.refuse_unknown_keys();
  // Cavitation cut-off (physics.md 6.3).
  MapReader cavitation = m.map("cavitation");
  f.cavitation.model = cavitation.choice(
      "model", NameTable<fluid::CavitationModel>(cavitation_model_names), f.cavitation.model);
  f.cavitation.p_min = cavitation.quantity("p_min", dim::pressure, f.cavitation.p_min);
  cavitation.refuse_unknown_keys();
  f.grid = read_grid(m.map("grid"), g);
  MapReader scheme = m.map("scheme");
  f.scheme.flux =
      scheme.choice("flux", NameTable<fluid::FluxScheme>(flux_scheme_names), f.scheme.flux);
  f.scheme.limiter =
      scheme.choice("limiter", NameTable<fluid::Limiter>(limiter_names), f.scheme.limiter);
  f.scheme.integrator = scheme.choice("integrator", NameTable<fluid::Integrator>(integrator_names),
                                      f.scheme.integrator);
  scheme.refuse_unknown_keys();
  MapReader boundary = m.map("boundary");
  f.boundary.far_field = boundary.choice("far_field", NameTable<fluid::FarField>(far_field_names),
                                         f.boundary.far_field);
  if (boundary.has("lateral")) {
    // The sides parallel to the axis (y+, and z+ in 3D): zero-gradient outflow instead of the
    // far field (whose incoming invariant is the incident wave's free field).
    const auto lateral =
        boundary.choice("lateral", NameTable<fluid::SideCondition>(lateral_side_names),
                        fluid::SideCondition::non_reflecting);
    f.boundary.sides[3] = lateral;
    if (g == Geometry::three_d) f.boundary.sides[5] = lateral;
    for (int a = 1; g == Geometry::three_d && a < 3; ++a)
      if (!lower_side_is_symmetry(g, f.grid.symmetry, a)) f.boundary.sides[2 * a] = lateral;
  }
  boundary.refuse_unknown_keys();
  MapReader initial = m.map("initial");
  f.initial.type =
      initial.choice("type", NameTable<fluid::InitialType>(initial_type_names),
                     has_shock ? fluid::InitialType::incident_shock : fluid::InitialType::ambient);
  f.initial.x0 = initial.quantity("x0", dim::length, f.initial.x0);
  State1D ambient_state{f.ambient.rho, 0.0, f.ambient.p};
  f.initial.left = read_primitive(initial.map("left"), ambient_state);
  f.initial.right = read_primitive(initial.map("right"), ambient_state);
  if (f.initial.type == fluid::InitialType::riemann &&
      !(initial.has("left") && initial.has("right")))
    initial.fail("type", "a riemann initial state needs both 'left' and 'right' states");
  if (f.initial.type == fluid::InitialType::incident_shock && !has_shock)
    initial.fail("type", "incident_shock needs a 'shock' block at the top level");
  initial.refuse_unknown_keys();
  m.refuse_unknown_keys();
  return f;
}

solid::SolidOptions read_solid(MapReader m, Geometry g, const std::filesystem::path& base_dir) {
  solid::SolidOptions s;
  MapReader body = m.map("body");
  s.body.shape = body.choice("shape", NameTable<solid::BodyShape>(body_shape_names), s.body.shape);
  s.body.length = body.quantity("length", dim::length, s.body.length);
  s.body.diameter = body.quantity("diameter", dim::length, s.body.diameter);
  s.body.file = body.text("file", "");
  const auto offset = body.quantities("offset", dim::length, {0.0, 0.0, 0.0});
  if (offset.size() != 3)
    body.fail("offset",
              fmt::format("got {} values, expected three lengths [dx, dy, dz]", offset.size()));
  std::copy(offset.begin(), offset.end(), s.body.offset.begin());
  if (body.has("rotate")) {
    MapReader rotate = body.map("rotate");
    const auto axis = rotate.quantities("axis", dim::none, {});
    if (axis.size() != 3)
      rotate.fail("axis",
                  fmt::format("got {} values, expected a direction [ax, ay, az]", axis.size()));
    std::copy(axis.begin(), axis.end(), s.body.rotate.axis.begin());
    s.body.rotate.angle = rotate.number("angle", 0.0);
    rotate.refuse_unknown_keys();
  }
  if (s.body.shape == solid::BodyShape::gmsh && !s.body.file.empty() &&
      std::filesystem::path(s.body.file).is_relative() && !base_dir.empty())
    s.body.file = (base_dir / s.body.file).lexically_normal().string();
  body.refuse_unknown_keys();
  s.h = m.quantity("h", dim::length, s.h);
  s.element = m.choice("element", NameTable<solid::AxisymmetricElement>(element_names), s.element);
  MapReader material = m.map("material");
  s.material.E = material.quantity("E", dim::pressure, s.material.E);
  s.material.nu = material.number("nu", s.material.nu);
  s.material.rho = material.quantity("rho", dim::density, s.material.rho);
  material.refuse_unknown_keys();
  MapReader damage = m.map("damage");
  s.damage.model =
      damage.choice("model", NameTable<solid::DamageModel>(damage_model_names), s.damage.model);
  if (damage.is_map("sigma_star")) { // physics.md 6.5: a statistical specimen
    MapReader strength = damage.map("sigma_star");
    auto& sc = s.damage.scatter;
    sc.distribution = strength.choice(
        "distribution", NameTable<solid::StrengthDistribution>(strength_distribution_names),
        solid::StrengthDistribution::weibull);
    s.damage.sigma_star = strength.quantity("median", dim::pressure, s.damage.sigma_star);
    sc.modulus = strength.number("modulus", sc.modulus);
    sc.correlation_length = strength.quantity("correlation_length", dim::length, 0.0);
    const double seed = strength.number("seed", 1.0);
    if (!(seed >= 0.0) || seed != std::floor(seed) || seed > 9007199254740992.0)
      strength.fail("seed", fmt::format("expected a whole number from 0 to 2^53, got {}", seed));
    sc.seed = static_cast<std::uint64_t>(seed);
    strength.refuse_unknown_keys();
  } else {
    s.damage.sigma_star = damage.quantity("sigma_star", dim::pressure, s.damage.sigma_star);
  }
  s.damage.s = damage.number("s", s.damage.s);
  s.damage.alpha = damage.number("alpha", s.damage.alpha);
  s.damage.D_c = damage.number("D_c", s.damage.D_c);
  if (damage.has("release_time"))
    s.damage.release_time = damage.quantity("release_time", dim::time, 0.0);
  if (damage.has("erode_dangling"))
    s.damage.erode_dangling = damage.boolean("erode_dangling", true);
  MapReader regularization = damage.map("regularization");
  auto& reg = s.damage.regularization;
  reg.type = regularization.choice("type", NameTable<solid::Regularization>(regularization_names),
                                   reg.type);
  reg.length = regularization.quantity("length", dim::length, reg.length);
  reg.update_interval = regularization.quantity("update_interval", dim::time, reg.update_interval);
  regularization.refuse_unknown_keys();
  damage.refuse_unknown_keys();
  MapReader viscosity = m.map("bulk_viscosity");
  s.bulk_viscosity.linear = viscosity.number("linear", s.bulk_viscosity.linear);
  s.bulk_viscosity.quadratic = viscosity.number("quadratic", s.bulk_viscosity.quadratic);
  viscosity.refuse_unknown_keys();
  s.dt_safety = m.number("dt_safety", s.dt_safety);
  s.fracture_elements = m.integer("fracture_elements", s.fracture_elements);
  s.surface_energy = m.quantity("surface_energy", dim::surface_energy, s.surface_energy);
  (void)g;
  m.refuse_unknown_keys();
  return s;
}

// solid.load (solid-only runs): surface_pressure as soon as the block is given.
LoadOptions read_load(MapReader load, bool given, const std::filesystem::path& base_dir) {
  LoadOptions l;
  l.type = load.choice("type", NameTable<LoadType>(load_type_names),
                       given ? LoadType::surface_pressure : LoadType::none);
  l.faces = load.choice<std::string>("faces",
                                     {{"proximal", "proximal"},
                                      {"distal", "distal"},
                                      {"lateral", "lateral"},
                                      {"wetted", "wetted"}},
                                     l.faces);
  l.waveform = read_waveform(load.map("waveform"), base_dir);
  load.refuse_unknown_keys();
  return l;
}

const std::vector<std::string> fluid_probe_fields{"rho", "u", "v", "w", "p"};
const std::vector<std::string> solid_probe_fields{
    "ux", "uy", "uz", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sigma_tt", "sigma1", "D"};

ProbeOptions read_probe(MapReader m, int n_dims) {
  ProbeOptions p;
  p.name = m.text("name", "");
  if (p.name.empty()) m.fail("name", "every probe needs a name (it names probes/NAME.csv)");
  if (p.name.find_first_of("/\\ ") != std::string::npos) m.fail("name", "use a plain file name");
  p.from = m.quantities("from", dim::length, {});
  p.to = m.quantities("to", dim::length, p.from);
  if (static_cast<int>(p.from.size()) != n_dims)
    m.fail("from", fmt::format("expected {} coordinate(s) for this geometry", n_dims));
  if (static_cast<int>(p.to.size()) != n_dims)
    m.fail("to", fmt::format("expected {} coordinate(s) for this geometry", n_dims));
  p.n = m.integer("n", p.from == p.to ? 1 : 100);
  if (p.n < 1) m.fail("n", "expected at least one point");
  p.fields = m.texts("fields", {});
  if (p.fields.empty()) m.fail("fields", "name at least one field");
  for (const auto& f : p.fields) {
    const bool known = std::find(fluid_probe_fields.begin(), fluid_probe_fields.end(), f) !=
                           fluid_probe_fields.end() ||
                       std::find(solid_probe_fields.begin(), solid_probe_fields.end(), f) !=
                           solid_probe_fields.end();
    if (!known) {
      std::vector<std::string> all = fluid_probe_fields;
      all.insert(all.end(), solid_probe_fields.begin(), solid_probe_fields.end());
      std::string guess = closest_key(f, all);
      m.fail("fields", fmt::format("unknown field '{}'{}; known: {}", f,
                                   guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                                   fmt::join(all, ", ")));
    }
  }
  p.every = m.quantity("every", dim::time, 0.0);
  p.at = m.quantities("at", dim::time, {});
  if (p.every < 0.0) m.fail("every", "expected a non-negative interval");
  if (p.every == 0.0 && p.at.empty()) m.fail("every", "give 'every' or 'at' (when to sample)");
  m.refuse_unknown_keys();
  return p;
}

// output.fields: `all` (the default) or a list of vtk_field_names; all is stored as none.
std::vector<std::string> read_vtk_fields(MapReader& m) {
  std::vector<std::string> fields;
  const std::vector<std::string> given = m.texts("fields", {"all"});
  if (given.empty()) m.fail("fields", "name at least one array, or all (the default)");
  for (const auto& f : given) {
    if (f == "all" && given.size() == 1) return {};
    if (std::find(vtk_field_names.begin(), vtk_field_names.end(), f) == vtk_field_names.end()) {
      const std::string guess = closest_key(f, vtk_field_names);
      m.fail("fields", fmt::format("unknown array '{}'{}; known: {} (or all)", f,
                                   guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                                   fmt::join(vtk_field_names, ", ")));
    }
    if (std::find(fields.begin(), fields.end(), f) == fields.end()) fields.push_back(f);
  }
  return fields;
}

CheckpointOptions read_checkpoint(MapReader m) {
  CheckpointOptions c;
  c.every = m.quantity("every", dim::time, c.every);
  c.wall = m.quantity("wall", dim::time, c.wall);
  if (c.every < 0.0)
    m.fail("every", "expected a non-negative interval of simulated time (0 = no periodic "
                    "checkpoints)");
  if (c.wall < 0.0)
    m.fail("wall", "expected a non-negative wall-clock interval such as 30 min (0 = none)");
  m.refuse_unknown_keys();
  return c;
}

OutputOptions read_output(MapReader m, const std::string& name, int n_dims) {
  OutputOptions o;
  o.dir = m.text("dir", "out/" + name);
  o.every = m.quantity("every", dim::time, o.every);
  o.at = m.quantities("at", dim::time, {});
  o.history_every = m.quantity("history_every", dim::time, o.history_every);
  if (o.every < 0.0)
    m.fail("every", "expected a non-negative interval (0 = no periodic snapshots)");
  std::sort(o.at.begin(), o.at.end());
  o.fields = read_vtk_fields(m);
  o.history_memory = m.boolean("history_memory", o.history_memory);
  for (auto& probe : m.list_of_maps("probes")) o.probes.push_back(read_probe(probe, n_dims));
  for (std::size_t i = 0; i < o.probes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (o.probes[i].name == o.probes[j].name)
        m.fail("probes", fmt::format("two probes are named '{}'", o.probes[i].name));
  o.checkpoint = read_checkpoint(m.map("checkpoint"));
  m.refuse_unknown_keys();
  return o;
}

CaseOptions read_case(MapReader top, const std::filesystem::path& base_dir) {
  CaseOptions c;
  c.name = top.text("name", c.name);
  c.geometry = top.choice("geometry", NameTable<Geometry>(geometry_names), c.geometry);
  MapReader time = top.map("time");
  c.time.end = time.quantity("end", dim::time, c.time.end);
  const double cfl = time.quantity("cfl", dim::none, fluid::FluidOptions{}.cfl); // FluidOptions
  c.time.dt = time.quantity("dt", dim::time, c.time.dt);
  if (c.time.end <= 0.0) time.fail("end", "expected a positive end time");
  if (c.time.dt < 0.0)
    time.fail("dt", "expected a positive step (or leave it out for the CFL step)");
  time.refuse_unknown_keys();

  const bool has_solid = top.has("solid"), has_fluid_block = top.has("fluid"),
             has_shock = top.has("shock");
  c.has_fluid = has_fluid_block || has_shock || !has_solid;
  if (has_shock) c.shock = read_shock(top.map("shock"), base_dir);
  c.fluid = read_fluid(top.map("fluid"), c.geometry, has_shock);
  c.fluid.cfl = cfl;
  checked(top, [&] { fluid::validate(c.fluid); });
  if (has_solid) {
    if (c.geometry == Geometry::one_d || c.geometry == Geometry::two_d)
      top.fail("solid", "a solid body needs geometry axisymmetric or 3d");
    MapReader solid = top.map("solid");
    c.load = read_load(solid.map("load"), solid.has("load"), base_dir);
    c.solid = read_solid(solid, c.geometry, base_dir);
    c.solid->body.symmetry = c.fluid.grid.symmetry; // the body is cut as the domain is
    checked(top, [&] { solid::validate(*c.solid); });
    if (!c.has_fluid && c.load.type == LoadType::none)
      top.fail("solid", "a solid-only case needs solid.load (a prescribed surface pressure)");
  }
  MapReader coupling = top.map("coupling");
  c.coupling.order = coupling.choice(
      "flux", NameTable<coupling::InterfaceOrder>(interface_order_names), c.coupling.order);
  c.coupling.research_fraction = coupling.number("research_fraction", c.coupling.research_fraction);
  c.coupling.min_gap_cells = coupling.integer("min_gap_cells", c.coupling.min_gap_cells);
  coupling.refuse_unknown_keys();
  checked(top, [&] { coupling::validate(c.coupling); });
  MapReader shots = top.map("shots");
  c.shots.count = shots.integer("count", c.shots.count);
  if (c.shots.count < 1)
    shots.fail("count", fmt::format("got {}, expected at least 1 shot", c.shots.count));
  if (c.shots.count > 1 && !c.solid)
    shots.fail("count", fmt::format("{} shots need a solid body: the damage is what a shot "
                                    "leaves for the next",
                                    c.shots.count));
  c.shots.stop_at_fracture = shots.boolean("stop_at_fracture", c.shots.stop_at_fracture);
  shots.refuse_unknown_keys();
  MapReader parallel = top.map("parallel");
  if (parallel.has("solid"))
    c.parallel.solid =
        parallel.choice("solid", NameTable<SolidRanks>(solid_ranks_names), SolidRanks::partitioned);
  parallel.refuse_unknown_keys();
  c.output = read_output(top.map("output"), c.name, dimensions(c.geometry));
  top.refuse_unknown_keys();
  return c;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

} // namespace

std::string closest_key(std::string_view word, std::span<const std::string> candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

CaseOptions parse_case(std::string_view yaml, std::string_view source,
                       std::span<const std::string> overrides,
                       const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}: not valid YAML: {}", source, e.mark.line + 1, e.msg));
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw InputError(fmt::format("{}:{}: expected a map of keys at the top level (name: ..., "
                                 "geometry: ...), got {}",
                                 source, std::max(root.Mark().line, 0) + 1,
                                 detail::shown_as_root(root)));
  for (const auto& assignment : overrides) apply_override(root, assignment);
  auto name = std::make_shared<const std::string>(source);
  auto set = std::make_shared<const std::vector<std::string>>(overrides.begin(), overrides.end());
  try {
    return read_case(MapReader(root, "", name, set), base_dir);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: {}", source, e.mark.line + 1, e.msg));
  }
}

CaseOptions load_case(const std::filesystem::path& file, std::span<const std::string> overrides) {
  std::ifstream in(file);
  if (!in || !detail::is_file(file.string()))
    throw InputError(fmt::format("cannot open case file '{}'", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  return parse_case(text.str(), file.string(), overrides, file.parent_path());
}

} // namespace shockfrac::io
