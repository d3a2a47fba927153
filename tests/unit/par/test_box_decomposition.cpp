// Box decomposition: least halo area, equal cell counts, refusal of boxes thinner than the stencil.
#include "core/error.hpp"
#include "par/box_decomposition.hpp"
#include "par/communicator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace shockfrac::par {
namespace {

using Dims = std::array<int, 3>;

TEST(BoxDecomposition, SplitsTheLongAxisOfAFlatGrid) {
  EXPECT_EQ(choose_box_dims({400, 100, 1}, 2, 2, 3), (Dims{2, 1, 1}));
  EXPECT_EQ(choose_box_dims({100, 400, 1}, 2, 2, 3), (Dims{1, 2, 1}));
  EXPECT_EQ(choose_box_dims({100, 100, 100}, 3, 8, 3), (Dims{2, 2, 2}));
  EXPECT_EQ(choose_box_dims({400, 100, 1}, 2, 4, 3), (Dims{4, 1, 1}));
}

TEST(BoxDecomposition, NeverSplitsAnInactiveAxis) {
  EXPECT_EQ(choose_box_dims({12, 1, 1}, 1, 3, 3), (Dims{3, 1, 1}));
  EXPECT_EQ(choose_box_dims({30, 300, 1}, 2, 3, 3), (Dims{1, 3, 1}));
}

TEST(BoxDecomposition, RefusesBoxesThinnerThanTheStencilNamingCountAndAxis) {
  EXPECT_EQ(choose_box_dims({6, 40, 1}, 2, 2, 3), (Dims{1, 2, 1}));
  try {
    choose_box_dims({8, 1, 1}, 1, 3, 3);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("3 ranks"));
    EXPECT_THAT(e.what(), testing::HasSubstr("along x"));
    EXPECT_THAT(e.what(), testing::HasSubstr("at most 2 ranks"));
  }
  EXPECT_THROW(choose_box_dims({8, 1, 1}, 1, 0, 3), InputError);
}

TEST(BoxDecomposition, RangesCoverTheAxisWithCountsWithinOne) {
  int next = 0;
  for (int r = 0; r < 4; ++r) {
    const auto range = box_range(10, 4, r);
    EXPECT_EQ(range[0], next);
    EXPECT_GE(range[1] - range[0], 2);
    EXPECT_LE(range[1] - range[0], 3);
    next = range[1];
  }
  EXPECT_EQ(next, 10);
}

TEST(Communicator, IsOneRankWithoutASession) {
  const Communicator& w = Communicator::world();
  EXPECT_EQ(w.size(), 1);
  EXPECT_TRUE(w.root());
  EXPECT_EQ(w.sum(2.5), 2.5);
  EXPECT_EQ(w.min(-1.0), -1.0);
  std::vector<double> v{1, 2};
  w.sum(std::span<double>(v));
  EXPECT_EQ(v, (std::vector<double>{1, 2}));
  EXPECT_EQ(w.gather(v), v);
  CartesianPlace place;
  const Communicator one = w.cartesian({1, 1, 1}, place);
  EXPECT_EQ(one.size(), 1);
  EXPECT_EQ(place.neighbours, (std::array<int, 6>{-1, -1, -1, -1, -1, -1}));
}

} // namespace
} // namespace shockfrac::par
