// Corner cells of the embedded boundary (coupling/wall_corners.hpp): a cell is a corner when two
// of its crossed faces see wall normals more than 45 degrees apart; every face of the cell is
// marked, whatever the order of the faces.
#include "coupling/wall_corners.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace shockfrac::coupling {
namespace {

InterfaceCrossing face(std::size_t cell, double angle) {
  InterfaceCrossing f;
  f.fluid_cell = cell;
  f.hit.normal = {std::cos(angle), std::sin(angle), 0.0};
  return f;
}

TEST(WallCorners, MarksEveryFaceOfCellsWhoseWallsDiffer) {
  const double deg = std::acos(-1.0) / 180;
  // cell 7: one face; cell 3: 0 and 40 degrees (a flat wall's staircase, curved a little);
  // cell 5: 0, 10 and 50 degrees (a concave edge); cell 9: 0 and 180 degrees (the two sides of a
  // crack one cell wide). Faces interleaved, as the intersector lists them.
  const std::vector<InterfaceCrossing> faces{
      face(5, 0),        face(3, 0),        face(7, 0),         face(9, 0),
      face(5, 10 * deg), face(3, 40 * deg), face(9, 180 * deg), face(5, 50 * deg)};
  std::vector<std::uint32_t> order;
  std::vector<std::uint8_t> corner;
  mark_corner_faces(faces, order, corner);
  const std::vector<std::uint8_t> expected{1, 0, 0, 1, 1, 0, 1, 1};
  EXPECT_EQ(corner, expected);
  // Just either side of 45 degrees.
  mark_corner_faces(std::vector{face(1, 0), face(1, 44.9 * deg)}, order, corner);
  EXPECT_EQ(corner, (std::vector<std::uint8_t>{0, 0}));
  mark_corner_faces(std::vector{face(1, 0), face(1, 45.1 * deg)}, order, corner);
  EXPECT_EQ(corner, (std::vector<std::uint8_t>{1, 1}));
  mark_corner_faces({}, order, corner);
  EXPECT_TRUE(corner.empty());
}

} // namespace
} // namespace shockfrac::coupling
