// The case file's parallel.solid (design.md 6): partitioned when unset (one shot or a sequence),
// read, refused with the key and the value when unknown, and written back by case.resolved.yaml.
#include "io/case.hpp"
#include "support/case_error.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;

namespace {
const std::string coupled = "geometry: axisymmetric\nshock: {}\nsolid: {}\n";
}

TEST(CaseParallel, TheSolidIsPartitionedUnlessReplicatedIsAsked) {
  EXPECT_EQ(io::parse_case(coupled, "c").solid_ranks(), io::SolidRanks::partitioned);
  EXPECT_EQ(io::parse_case(coupled + "shots: {count: 2}\n", "c").solid_ranks(),
            io::SolidRanks::partitioned);
  const io::CaseOptions c = io::parse_case(coupled + "parallel: {solid: replicated}\n", "c");
  EXPECT_EQ(c.solid_ranks(), io::SolidRanks::replicated);
  const std::string text = io::resolved_case_yaml(c);
  EXPECT_TRUE(test::contains(text, "solid: replicated")) << text;
  EXPECT_EQ(io::parse_case(text, "case.resolved.yaml").solid_ranks(), io::SolidRanks::replicated);
}

TEST(CaseParallel, UnknownLayoutsAreRefused) {
  const std::string unknown = test::case_error(coupled + "parallel: {solid: scattered}\n");
  EXPECT_TRUE(test::contains(unknown, "parallel.solid")) << unknown;
  EXPECT_TRUE(test::contains(unknown, "scattered")) << unknown;
  const io::CaseOptions sequence =
      io::parse_case(coupled + "shots: {count: 3}\nparallel: {solid: partitioned}\n", "c");
  EXPECT_EQ(sequence.solid_ranks(), io::SolidRanks::partitioned);
}
