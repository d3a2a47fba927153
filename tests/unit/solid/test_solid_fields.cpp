// restrict_to_cells (solid_fields.hpp): a partitioned solid's piece keeps its cells, their
// fields and the nodes they use, renumbered in their order of use.
#include "core/error.hpp"
#include "solid/solid_fields.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::solid;

TEST(SolidFields, RestrictedToCellsKeepsTheirNodesAndFields) {
  // Three triangles over nodes 0-4: (0 1 2), (1 3 2), (3 4 2).
  SolidFields all;
  for (int n = 0; n < 5; ++n)
    for (int k = 0; k < 3; ++k) {
      all.points.push_back(10.0 * n + k);
      all.displacement.push_back(100.0 * n + k);
      all.velocity.push_back(-100.0 * n - k);
    }
  all.connectivity = {0, 1, 2, 1, 3, 2, 3, 4, 2};
  all.offsets = {3, 6, 9};
  all.types = {5, 5, 5};
  for (int e = 0; e < 3; ++e) {
    for (int c = 0; c < 6; ++c) all.stress.push_back(10.0 * e + c);
    all.sigma1.push_back(1.0 + e);
    all.damage.push_back(0.1 * e);
    all.eroded.push_back(e == 2 ? 1.0 : 0.0);
    all.strength.push_back(5.0 + e);
  }
  const std::vector<std::uint8_t> keep{0, 1, 1};
  const SolidFields piece = restrict_to_cells(all, keep);
  // Nodes 1 3 2 4 in their order of use become 0 1 2 3.
  EXPECT_EQ(piece.connectivity, (std::vector<std::int64_t>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(piece.offsets, (std::vector<std::int64_t>{3, 6}));
  EXPECT_EQ(piece.types, (std::vector<std::uint8_t>{5, 5}));
  const int old_of_new[] = {1, 3, 2, 4};
  ASSERT_EQ(piece.points.size(), 12u);
  for (int n = 0; n < 4; ++n)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(piece.points[3 * n + k], all.points[3 * old_of_new[n] + k]);
      EXPECT_EQ(piece.displacement[3 * n + k], all.displacement[3 * old_of_new[n] + k]);
      EXPECT_EQ(piece.velocity[3 * n + k], all.velocity[3 * old_of_new[n] + k]);
    }
  EXPECT_EQ(piece.stress.size(), 12u);
  EXPECT_EQ(piece.stress[6], 20.0); // the third cell's xx
  EXPECT_EQ(piece.sigma1, (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(piece.damage, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(piece.eroded, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(piece.strength, (std::vector<double>{6.0, 7.0}));
  // No statistical strengths: none in the piece; a flag per cell is required.
  all.strength.clear();
  EXPECT_TRUE(restrict_to_cells(all, keep).strength.empty());
  EXPECT_THROW(restrict_to_cells(all, std::vector<std::uint8_t>{1, 1}), Error);
}
