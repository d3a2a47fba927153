// The case file's solid.damage.sigma_star as a statistical specimen (physics.md 6.5): read,
// validated with the key and the value, and written back by case.resolved.yaml.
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

const std::string coupled = "geometry: axisymmetric\nshock: {}\n";
const std::string weibull = coupled +
                            "solid: {damage: {sigma_star: {distribution: weibull, median: 15 MPa, "
                            "modulus: 8, correlation_length: 0.2 mm, seed: 42}}}\n";

} // namespace

TEST(CaseStrength, AScalarThresholdIsUniformAndAMapIsWeibull) {
  const io::CaseOptions uniform =
      io::parse_case(coupled + "solid: {damage: {sigma_star: 12 MPa}}\n", "c");
  EXPECT_FALSE(uniform.solid->damage.scatter.scattered());
  EXPECT_EQ(uniform.solid->damage.sigma_star, 12e6);
  const io::CaseOptions c = io::parse_case(weibull, "case.yaml");
  const auto& sc = c.solid->damage.scatter;
  EXPECT_TRUE(sc.scattered());
  EXPECT_EQ(c.solid->damage.sigma_star, 15e6);
  EXPECT_EQ(sc.modulus, 8.0);
  EXPECT_EQ(sc.correlation_length, 0.2e-3);
  EXPECT_EQ(sc.seed, 42u);
}

TEST(CaseStrength, ResolvedCaseWritesTheSpecimenBack) {
  const io::CaseOptions c = io::parse_case(weibull, "case.yaml");
  const std::string text = io::resolved_case_yaml(c);
  EXPECT_TRUE(contains(text, "distribution: weibull")) << text;
  EXPECT_TRUE(contains(text, "seed: 42")) << text;
  const io::CaseOptions back = io::parse_case(text, "case.resolved.yaml");
  EXPECT_EQ(back.solid->damage.sigma_star, 15e6);
  EXPECT_EQ(back.solid->damage.scatter.modulus, 8.0);
  EXPECT_EQ(back.solid->damage.scatter.seed, 42u);
  EXPECT_EQ(io::resolved_case_yaml(back), text);
}

TEST(CaseStrength, BadSpecimensAreRefusedWithKeyAndValue) {
  const std::string modulus = error_of("solid: {damage: {sigma_star: {modulus: -2}}}\n");
  EXPECT_TRUE(contains(modulus, "solid.damage.sigma_star.modulus")) << modulus;
  EXPECT_TRUE(contains(modulus, "-2")) << modulus;
  const std::string seed = error_of("solid: {damage: {sigma_star: {seed: 1.5}}}\n");
  EXPECT_TRUE(contains(seed, "solid.damage.sigma_star.seed")) << seed;
  EXPECT_TRUE(contains(seed, "1.5")) << seed;
  const std::string negative = error_of("solid: {damage: {sigma_star: {seed: -1}}}\n");
  EXPECT_TRUE(contains(negative, "expected a whole number")) << negative;
  const std::string lc = error_of("solid: {damage: {sigma_star: {correlation_length: -1 mm}}}\n");
  EXPECT_TRUE(contains(lc, "solid.damage.sigma_star.correlation_length")) << lc;
  const std::string typo = error_of("solid: {damage: {sigma_star: {medain: 10 MPa}}}\n");
  EXPECT_TRUE(contains(typo, "did you mean 'median'?")) << typo;
  const std::string dist = error_of("solid: {damage: {sigma_star: {distribution: gauss}}}\n");
  EXPECT_TRUE(contains(dist, "weibull")) << dist;
}
