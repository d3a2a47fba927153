// Case loading: the issue's example loads; every kind of mistake gives a located message.
#include "core/error.hpp"
#include "io/case.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;

namespace {

const char* example = R"(name: validation
geometry: axisymmetric
time: {end: 10 us, cfl: 0.5}
fluid:
  eos: {gamma: 6.12, p_inf: 343 MPa}
  ambient: {rho: 1000 kg/m3, p: 0.1 MPa}
  grid:
    min: [-20 mm, 0 mm]
    max: [16 mm, 12 mm]
    h: 0.05 mm
    refine: {min: [-18 mm, 0 mm], max: [11.5 mm, 5.5 mm]}
    stretch: 1.08
  scheme: {flux: hllc, limiter: van_leer, integrator: rk4}
  boundary: {far_field: non_reflecting}
  initial: {type: incident_shock}
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.03 mm
  material: {E: 27.4 GPa, nu: 0.27, rho: 1995 kg/m3}
  damage: {model: tuler_butcher, sigma_star: 16.3 MPa, s: 3.5, alpha: 4.05e-6, D_c: 0.5}
shock:
  waveform: {model: eq22, alpha: 1.45, beta: 4.6, t1: 0.00217, duration: 10 us, p_max: 52 MPa}
  front: -3 mm
  radial_profile: lithotripter_focal
  incident_velocity: simple_wave
output:
  dir: out/validation
  every: 0.5 us
  at: [4.21 us, 6.45 us, 7.25 us]
  probes:
    - {name: L3, from: [0 mm, 0 mm], to: [10.34 mm, 0 mm], n: 346, fields: [sigma1, D], every: 0.05 us}
    - {name: tube, from: [-5 mm, 0 mm], to: [5 mm, 0 mm], n: 800, fields: [rho, u, p], at: [1.5 us]}
)";

std::string error_of(const std::string& yaml, std::vector<std::string> overrides = {}) {
  try {
    io::parse_case(yaml, "case.yaml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(CaseFile, IssueExampleLoads) {
  io::CaseOptions c = io::parse_case(example, "case.yaml");
  EXPECT_EQ(c.name, "validation");
  EXPECT_EQ(c.geometry, Geometry::axisymmetric);
  EXPECT_DOUBLE_EQ(c.time.end, 10e-6);
  EXPECT_DOUBLE_EQ(c.fluid.eos.p_inf, 343e6);
  EXPECT_DOUBLE_EQ(c.fluid.grid.h, 0.05e-3);
  ASSERT_TRUE(c.fluid.grid.refine);
  EXPECT_DOUBLE_EQ(c.fluid.grid.refine_max[0], 11.5e-3);
  ASSERT_TRUE(c.solid.has_value());
  EXPECT_DOUBLE_EQ(c.solid->body.length, 10.34e-3);
  EXPECT_DOUBLE_EQ(c.solid->damage.alpha, 4.05e-6);
  ASSERT_TRUE(c.shock.has_value());
  EXPECT_DOUBLE_EQ(c.shock->waveform.p_max, 52e6);
  EXPECT_EQ(c.shock->radial_profile, waveform::RadialProfile::lithotripter_focal);
  ASSERT_EQ(c.output.probes.size(), 2u);
  EXPECT_EQ(c.output.probes[0].n, 346);
  EXPECT_DOUBLE_EQ(c.output.probes[1].at[0], 1.5e-6);
  EXPECT_EQ(c.output.at.size(), 3u);
}

TEST(CaseFile, DefaultsComeFromPhysicsMd) {
  io::CaseOptions c = io::parse_case("geometry: axisymmetric\nshock: {}\n", "case.yaml");
  EXPECT_DOUBLE_EQ(c.fluid.eos.gamma, 6.12);
  EXPECT_DOUBLE_EQ(c.fluid.ambient.p, 1e5);
  EXPECT_DOUBLE_EQ(c.shock->front, -3e-3);
  EXPECT_DOUBLE_EQ(c.shock->waveform.alpha, 1.45);
  EXPECT_DOUBLE_EQ(c.shock->waveform.beta, 4.6);
  EXPECT_EQ(c.fluid.initial.type, fluid::InitialType::incident_shock);
  EXPECT_EQ(c.output.dir, "out/case");
  io::CaseOptions s = io::parse_case(
      "geometry: 3d\nsolid: {load: {faces: proximal, waveform: {preset: SW-A4}}}\n", "case.yaml");
  EXPECT_FALSE(s.has_fluid);
  EXPECT_DOUBLE_EQ(s.solid->material.E, 27.4e9);
  EXPECT_DOUBLE_EQ(s.solid->damage.sigma_star, 16.3e6);
  EXPECT_DOUBLE_EQ(s.solid->damage.D_c, 0.5);
  EXPECT_EQ(s.load.type, io::LoadType::surface_pressure);
}

TEST(CaseFile, UnknownKeyIsRefusedWithSuggestionAndLine) {
  std::string yaml = example;
  yaml.replace(yaml.find("p_inf: 343"), 5, "pinf");
  EXPECT_EQ(error_of(yaml),
            "case.yaml:5: fluid.eos.pinf: unknown key 'pinf' (did you mean 'p_inf'?)");
}

TEST(CaseFile, WrongUnitNamesKeyLineAndValue) {
  std::string yaml = example;
  yaml.replace(yaml.find("front: -3 mm"), 12, "front: 52 MPa");
  EXPECT_EQ(error_of(yaml),
            "case.yaml:23: shock.front: expected a length, got '52 MPa' (a pressure)");
}

TEST(CaseFile, WrongTypeAndBadValuesAreRefused) {
  EXPECT_NE(error_of("time: {end: [1 us, 2 us]}\n")
                .find("case.yaml:1: time.end: expected a single value"),
            std::string::npos);
  EXPECT_NE(error_of("fluid: {scheme: {flux: hlc}}\n").find("did you mean 'hllc'?"),
            std::string::npos);
  EXPECT_NE(
      error_of("fluid: {grid: {h: -1 mm}}\n").find("fluid.grid.h: expected a positive spacing"),
      std::string::npos);
  EXPECT_NE(
      error_of("fluid: {grid: {min: [0 mm, 0 mm], max: [-1 mm, 1 mm]}}\n").find("fluid.grid.max"),
      std::string::npos);
  EXPECT_NE(error_of("time: {cfl: 1.5}\n").find("time.cfl"), std::string::npos);
  EXPECT_NE(
      error_of("fluid: {grid: {min: [0 mm], max: [1 mm]}}\n").find("expected 2 coordinate(s)"),
      std::string::npos);
  EXPECT_NE(error_of("shock: {waveform: {preset: SW-A4, alpha: 2}}\n").find("give one source"),
            std::string::npos);
  EXPECT_NE(error_of("shock: {waveform: {preset: SW-A9}}\n")
                .find("case.yaml:1: shock.waveform.preset: unknown preset 'SW-A9'"),
            std::string::npos);
  EXPECT_NE(error_of("shock: {waveform: {trace: nowhere.csv}}\n").find("no trace file"),
            std::string::npos);
  EXPECT_NE(error_of("fluid: {eos: 3}\n").find("fluid.eos: expected a block of keys"),
            std::string::npos);
  EXPECT_NE(error_of("solid: {material: {nu: 0.5}}\n").find("solid.material.nu"),
            std::string::npos);
  EXPECT_NE(error_of("coupling: {min_gap_cells: 0}\n")
                .find("case.yaml:1: coupling.min_gap_cells: got 0, expected 1"),
            std::string::npos);
}

TEST(CaseFile, MissingRequiredValueIsRefused) {
  EXPECT_NE(error_of("fluid: {initial: {type: riemann, left: {p: 1 GPa}}}\n")
                .find("needs both 'left' and 'right'"),
            std::string::npos);
  EXPECT_NE(error_of("output: {probes: [{from: [0 mm, 0 mm], fields: [p], every: 1 us}]}\n")
                .find("output.probes[0].name: every probe needs a name"),
            std::string::npos);
  EXPECT_NE(error_of("solid: {}\n").find("needs solid.load"), std::string::npos);
}

TEST(CaseFile, SetOverridesAnyKey) {
  std::vector<std::string> set{"fluid.grid.h=0.1 mm", "shock.waveform={preset: SW-A4}",
                               "name=coarse", "solid.damage.s=2.5"};
  io::CaseOptions c = io::parse_case(example, "case.yaml", set);
  EXPECT_DOUBLE_EQ(c.fluid.grid.h, 0.1e-3);
  EXPECT_EQ(c.shock->waveform.preset, "SW-A4");
  EXPECT_EQ(c.name, "coarse");
  EXPECT_DOUBLE_EQ(c.solid->damage.s, 2.5);
  EXPECT_NE(
      error_of(example, {"fluid.grid.hh=1 mm"})
          .find("(--set fluid.grid.hh=1 mm): fluid.grid.hh: unknown key 'hh' (did you mean 'h'?)"),
      std::string::npos);
  EXPECT_NE(error_of(example, {"nonsense"}).find("expected key.path=value"), std::string::npos);
}

TEST(CaseFile, ResolvedYamlLoadsBackToTheSameOptions) {
  io::CaseOptions a =
      io::parse_case(example, "case.yaml",
                     std::vector<std::string>{"solid.element=quad4", "coupling.min_gap_cells=3"});
  std::string text = io::resolved_case_yaml(a);
  io::CaseOptions b = io::parse_case(text, "case.resolved.yaml");
  EXPECT_EQ(io::resolved_case_yaml(b), text);
  EXPECT_EQ(b.fluid.grid.refine_min, a.fluid.grid.refine_min);
  EXPECT_EQ(b.solid->damage.alpha, a.solid->damage.alpha);
  EXPECT_EQ(b.output.probes[0].every, a.output.probes[0].every);
  EXPECT_EQ(b.shock->waveform.p_max, a.shock->waveform.p_max);
  EXPECT_EQ(b.coupling.min_gap_cells, 3);
}

TEST(CaseFile, LateralFarFieldSides) {
  io::CaseOptions c =
      io::parse_case("geometry: 3d\nfluid: {boundary: {lateral: outflow}}\n", "case.yaml");
  ASSERT_TRUE(c.fluid.boundary.sides[3].has_value());
  EXPECT_EQ(*c.fluid.boundary.sides[3], fluid::SideCondition::outflow);
  EXPECT_EQ(*c.fluid.boundary.sides[5], fluid::SideCondition::outflow);
  EXPECT_FALSE(c.fluid.boundary.sides[1].has_value());
  EXPECT_EQ(io::resolved_case_yaml(io::parse_case(io::resolved_case_yaml(c), "r")),
            io::resolved_case_yaml(c));
  EXPECT_NE(
      error_of("geometry: 1d\nfluid: {boundary: {lateral: outflow}}\n").find("no lateral sides"),
      std::string::npos);
}

TEST(CaseFile, ClosestKeySuggestsOnlyLikelyTypos) {
  std::vector<std::string> keys{"gamma", "p_inf", "rho"};
  EXPECT_EQ(io::closest_key("gama", keys), "gamma");
  EXPECT_EQ(io::closest_key("pinf", keys), "p_inf");
  EXPECT_EQ(io::closest_key("temperature", keys), "");
}

TEST(CaseFile, SolidBulkViscosityIsOffByDefaultAndValidated) {
  const std::string solid_only =
      "geometry: axisymmetric\nsolid: {load: {faces: proximal, waveform: {preset: SW-A4}}}\n";
  io::CaseOptions off = io::parse_case(solid_only, "case.yaml");
  EXPECT_FALSE(off.solid->bulk_viscosity.enabled());
  io::CaseOptions on = io::parse_case(
      solid_only, "case.yaml",
      std::vector<std::string>{"solid.bulk_viscosity={linear: 0.06, quadratic: 1.5}"});
  EXPECT_DOUBLE_EQ(on.solid->bulk_viscosity.linear, 0.06);
  EXPECT_DOUBLE_EQ(on.solid->bulk_viscosity.quadratic, 1.5);
  const std::string text = io::resolved_case_yaml(on);
  EXPECT_EQ(io::parse_case(text, "resolved").solid->bulk_viscosity.quadratic, 1.5);
  EXPECT_NE(error_of(solid_only, {"solid.bulk_viscosity.linear=-0.1"})
                .find("solid.bulk_viscosity.linear: expected a coefficient >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(solid_only, {"solid.bulk_viscosity.cubic=1"})
                .find("solid.bulk_viscosity.cubic: unknown key"),
            std::string::npos);
}

TEST(CaseFile, DamageRegularizationAndReleaseAreReadValidatedAndRoundTrip) {
  const std::string solid_only =
      "geometry: axisymmetric\nsolid: {load: {faces: proximal, waveform: {preset: SW-A4}}}\n";
  const io::CaseOptions set = io::parse_case(
      solid_only, "case.yaml",
      std::vector<std::string>{"solid.damage.regularization={type: nonlocal, length: 0.2 mm}",
                               "solid.damage.release_time=40 ns"});
  EXPECT_EQ(set.solid->damage.regularization.type, solid::Regularization::nonlocal);
  EXPECT_DOUBLE_EQ(set.solid->damage.regularization.length, 0.2e-3);
  EXPECT_DOUBLE_EQ(set.solid->damage.release_time.value_or(-1), 40e-9);
  const std::string text = io::resolved_case_yaml(set);
  const io::CaseOptions back = io::parse_case(text, "resolved");
  EXPECT_EQ(back.solid->damage.regularization.type, solid::Regularization::nonlocal);
  EXPECT_DOUBLE_EQ(back.solid->damage.regularization.length, 0.2e-3);
  EXPECT_EQ(io::resolved_case_yaml(back), text);
  // auto release: none with local damage, l / (C_R / 2) with nonlocal (C_T = 2325 m/s from E, nu
  // and rho; Viktorov: C_R = 0.9211 C_T = 2142 m/s).
  const io::CaseOptions local = io::parse_case(
      solid_only, "case.yaml", std::vector<std::string>{"solid.damage.regularization.type=local"});
  EXPECT_EQ(solid::release_time(*local.solid), 0.0);
  auto nonlocal = *set.solid;
  nonlocal.damage.release_time.reset();
  EXPECT_NEAR(solid::release_time(nonlocal), 0.2e-3 / (0.5 * 2142.0), 0.001 * 0.2e-3 / 1071.0);
  EXPECT_NE(error_of(solid_only, {"solid.damage.regularization.type=gradient"})
                .find("solid.damage.regularization.type"),
            std::string::npos);
  EXPECT_NE(error_of(solid_only, {"solid.damage.regularization.length=-1mm"})
                .find("solid.damage.regularization.length: expected a positive length"),
            std::string::npos);
  EXPECT_NE(error_of(solid_only, {"solid.damage.release_time=-2 ns"})
                .find("solid.damage.release_time: expected a time >= 0"),
            std::string::npos);
}
