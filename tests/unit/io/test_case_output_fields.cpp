// output.fields (the VTK arrays of a snapshot) and output.history_memory: read, refused with the
// known names, and written back by case.resolved.yaml.
#include "io/case.hpp"
#include "support/case_error.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using test::contains;

namespace {

const std::string fluid_only = "geometry: axisymmetric\nshock: {}\n";

io::CaseOptions with(const std::vector<std::string>& sets) {
  return io::parse_case(fluid_only, "case.yaml", sets);
}

} // namespace

TEST(CaseOutputFields, AllByDefaultAndTheNamedOnesWhenGiven) {
  const io::CaseOptions all = with({});
  EXPECT_TRUE(all.output.fields.empty());
  EXPECT_FALSE(all.output.history_memory);
  EXPECT_TRUE(with({"output.fields=all"}).output.fields.empty());
  const io::CaseOptions some =
      with({"output.fields=[D, sigma1, p, D]", "output.history_memory=true"});
  EXPECT_EQ(some.output.fields, (std::vector<std::string>{"D", "sigma1", "p"}));
  EXPECT_TRUE(some.output.history_memory);
}

TEST(CaseOutputFields, UnknownNamesAreRefusedWithTheKnownOnes) {
  const std::string e = test::case_error(fluid_only + "output: {fields: [D, sigma_1]}\n");
  EXPECT_TRUE(contains(e, "case.yaml:3: output.fields: unknown array 'sigma_1' (did you mean "
                          "'sigma1'?); known: p, rho, velocity, active, displacement, stress, "
                          "sigma1, D, eroded, sigma_star (or all)"))
      << e;
  EXPECT_TRUE(contains(test::case_error(fluid_only + "output: {fields: []}\n"),
                       "output.fields: name at least one array"));
  EXPECT_TRUE(contains(test::case_error(fluid_only + "output: {history_memory: maybe}\n"),
                       "output.history_memory"));
}

TEST(CaseOutputFields, TheResolvedCaseKeepsTheChoice) {
  for (const auto& sets : std::vector<std::vector<std::string>>{
           {}, {"output.fields=[stress, p]", "output.history_memory=true"}}) {
    const io::CaseOptions c = with(sets);
    const std::string text = io::resolved_case_yaml(c);
    const io::CaseOptions back = io::parse_case(text, "resolved");
    EXPECT_EQ(back.output.fields, c.output.fields);
    EXPECT_EQ(back.output.history_memory, c.output.history_memory);
    EXPECT_EQ(io::resolved_case_yaml(back), text);
  }
  EXPECT_TRUE(contains(io::resolved_case_yaml(with({})), "fields: all"));
  EXPECT_TRUE(
      contains(io::resolved_case_yaml(with({"output.fields=[stress, p]"})), "fields: [stress, p]"));
}
