// The case file's parallel.solid (design.md 6): partitioned for one shot and replicated for a
// shot sequence when unset, read, refused with the key and the value where it cannot run, and
// written back by case.resolved.yaml.
#include "io/case.hpp"
#include "support/case_error.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;

namespace {
const std::string coupled = "geometry: axisymmetric\nshock: {}\nsolid: {}\n";
}

TEST(CaseParallel, TheSolidIsPartitionedForOneShotAndReplicatedForASequence) {
  EXPECT_EQ(io::parse_case(coupled, "c").solid_ranks(), io::SolidRanks::partitioned);
  EXPECT_EQ(io::parse_case(coupled + "shots: {count: 2}\n", "c").solid_ranks(),
            io::SolidRanks::replicated);
  const io::CaseOptions c = io::parse_case(coupled + "parallel: {solid: replicated}\n", "c");
  EXPECT_EQ(c.solid_ranks(), io::SolidRanks::replicated);
  const std::string text = io::resolved_case_yaml(c);
  EXPECT_TRUE(test::contains(text, "solid: replicated")) << text;
  EXPECT_EQ(io::parse_case(text, "case.resolved.yaml").solid_ranks(), io::SolidRanks::replicated);
}

TEST(CaseParallel, UnknownLayoutsAndPartitionedSequencesAreRefused) {
  const std::string unknown = test::case_error(coupled + "parallel: {solid: scattered}\n");
  EXPECT_TRUE(test::contains(unknown, "parallel.solid")) << unknown;
  EXPECT_TRUE(test::contains(unknown, "scattered")) << unknown;
  const std::string sequence =
      test::case_error(coupled + "shots: {count: 3}\nparallel: {solid: partitioned}\n");
  EXPECT_TRUE(test::contains(sequence, "parallel.solid")) << sequence;
  EXPECT_TRUE(test::contains(sequence, "shots.count = 3")) << sequence;
  EXPECT_TRUE(test::contains(sequence, "replicated")) << sequence;
}
