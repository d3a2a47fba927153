// The case file's fluid.cavitation block (physics.md 6.3): default, none, validation messages,
// and the round trip through case.resolved.yaml.
#include "core/error.hpp"
#include "io/case.hpp"
#include "support/case_error.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;

namespace {

using test::contains;
std::string error_of(const std::string& yaml) {
  return test::case_error(yaml);
}

} // namespace

TEST(CaseCavitation, DefaultIsTheCutoffAtMinus27MPa) {
  const io::CaseOptions c = io::parse_case("geometry: 1d\n", "case.yaml");
  EXPECT_EQ(c.fluid.cavitation.model, fluid::CavitationModel::cutoff);
  EXPECT_EQ(c.fluid.cavitation.p_min, -27e6);
  const std::string resolved = io::resolved_case_yaml(c);
  EXPECT_TRUE(contains(resolved, "cavitation:")) << resolved;
  EXPECT_TRUE(contains(resolved, "model: cutoff")) << resolved;
  EXPECT_TRUE(contains(resolved, "p_min: -27 MPa")) << resolved;
}

TEST(CaseCavitation, NoneAndACustomFloorAreRead) {
  const io::CaseOptions none =
      io::parse_case("geometry: 1d\nfluid: {cavitation: {model: none}}\n", "case.yaml");
  EXPECT_EQ(none.fluid.cavitation.model, fluid::CavitationModel::none);
  const io::CaseOptions custom =
      io::parse_case("geometry: 1d\nfluid: {cavitation: {p_min: -15 MPa}}\n", "case.yaml");
  EXPECT_EQ(custom.fluid.cavitation.model, fluid::CavitationModel::cutoff);
  EXPECT_EQ(custom.fluid.cavitation.p_min, -15e6);
  // Without the cut-off p_min is not used, so not checked.
  EXPECT_EQ(error_of("geometry: 1d\nfluid: {cavitation: {model: none, p_min: 1 MPa}}\n"), "");
}

TEST(CaseCavitation, BadModelAndFloorAreRefusedWithKeyValueAndExpectation) {
  const std::string model = error_of("fluid: {cavitation: {model: cutof}}\n");
  EXPECT_TRUE(contains(model, "case.yaml:1: fluid.cavitation.model")) << model;
  EXPECT_TRUE(contains(model, "cutof")) << model;
  EXPECT_TRUE(contains(model, "did you mean 'cutoff'?")) << model;
  const std::string above = error_of("fluid: {cavitation: {p_min: 0.2 MPa}}\n");
  EXPECT_TRUE(contains(above, "case.yaml:1: fluid.cavitation.p_min: got 200000 Pa, expected "
                              "-p_inf < p_min < ambient p (-343000000 Pa < p_min < 100000 Pa)"))
      << above;
  const std::string below = error_of("fluid: {cavitation: {p_min: -400 MPa}}\n");
  EXPECT_TRUE(contains(below, "fluid.cavitation.p_min: got -400000000 Pa")) << below;
  // The bounds follow the EOS and the ambient state.
  EXPECT_TRUE(contains(error_of("fluid: {eos: {p_inf: 20 MPa}, cavitation: {p_min: -27 MPa}}\n"),
                       "-20000000 Pa < p_min"));
  EXPECT_TRUE(
      contains(error_of("fluid: {cavitation: {p_min: 3 MPa}}\n"), "fluid.cavitation.p_min"));
  EXPECT_TRUE(contains(error_of("fluid: {cavitation: {p_min: -27 MPa, pmin: 1}}\n"),
                       "unknown key 'pmin' (did you mean 'p_min'?)"));
}

TEST(CaseCavitation, RoundTripsThroughTheResolvedCase) {
  for (const char* block :
       {"{model: cutoff, p_min: -12.5 MPa}", "{model: none}", "{model: none, p_min: -5 MPa}"}) {
    const io::CaseOptions a = io::parse_case(
        std::string("geometry: axisymmetric\nfluid: {cavitation: ") + block + "}\n", "case.yaml");
    const std::string text = io::resolved_case_yaml(a);
    const io::CaseOptions b = io::parse_case(text, "case.resolved.yaml");
    EXPECT_EQ(b.fluid.cavitation.model, a.fluid.cavitation.model) << block;
    EXPECT_EQ(b.fluid.cavitation.p_min, a.fluid.cavitation.p_min) << block;
    EXPECT_EQ(io::resolved_case_yaml(b), text) << block;
  }
}
