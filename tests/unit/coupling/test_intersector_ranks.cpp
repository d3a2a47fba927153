// The intersector of a distributed run (design.md 6), its ranks simulated by threads: boxes of a
// grid, each with the ghost-layer margin on its cut sides, give the one-box flags on every cell
// they hold (margin included, narrow gaps closed across the cuts), and their own interface faces
// are the one-box faces, in the one-box order once sorted by global_order().
#include "coupling/intersector.hpp"
#include "coupling/solver_adapters.hpp"
#include "fluid/grid.hpp"
#include "shapes.hpp"

#include <algorithm>
#include <barrier>
#include <gtest/gtest.h>
#include <numeric>
#include <thread>

using namespace shockfrac;
using namespace shockfrac::coupling;

namespace {

// Ranks as threads: each call is collective; the values go through one slot per rank.
class ThreadRanks {
public:
  explicit ThreadRanks(int n) : slots_(std::size_t(n)), sync_(n) {}
  class Rank final : public RankExchange {
  public:
    Rank(ThreadRanks& all, int rank) : all_(all), rank_(rank) {}
    void min(std::span<double> v) const override {
      const auto all = all_.share(rank_, v);
      for (std::size_t r = 0; r < all.size(); ++r)
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::min(v[i], all[r][i]);
    }
    std::vector<double> all_gather(std::span<const double> v) const override {
      std::vector<double> out;
      for (const auto& s : all_.share(rank_, v)) out.insert(out.end(), s.begin(), s.end());
      return out;
    }

  private:
    ThreadRanks& all_;
    int rank_;
  };

private:
  std::vector<std::vector<double>> share(int rank, std::span<const double> v) {
    slots_[std::size_t(rank)].assign(v.begin(), v.end());
    sync_.arrive_and_wait();
    auto all = slots_;
    sync_.arrive_and_wait();
    return all;
  }
  std::vector<std::vector<double>> slots_;
  std::barrier<> sync_;
};

struct Face {
  std::array<int, 3> fluid{};
  int axis = 0, side = 0;
  double theta = 0;
  bool matched = true;
  Vec3 point{};
  bool operator==(const Face&) const = default;
};

std::array<int, 3> global_cell(const Lattice& l, std::size_t cell) {
  return {l.first[0] + l.axis_index(cell, 0), l.first[1] + l.axis_index(cell, 1),
          l.first[2] + l.axis_index(cell, 2)};
}

Face face_of(const Lattice& l, const InterfaceCrossing& f) {
  return {global_cell(l, f.fluid_cell), f.axis, f.side, f.theta, f.matched, f.hit.point};
}

std::size_t grid_cells(const fluid::GridBox& b, const std::array<int, 3>& n) {
  std::size_t c = 1;
  for (int a = 0; a < 3; ++a) c *= std::size_t((b.hi[a] > 0 ? b.hi[a] : n[a]) - b.lo[a]);
  return c;
}

// The grid cut at `cuts` (interior cell indices per axis, ascending, excluding 0 and n) against
// the whole grid: flags of every held cell, the closed-cell count and the faces.
void expect_ranks_equal_one_box(Geometry g, const fluid::GridOptions& o, const Surface& s,
                                std::array<std::vector<int>, 3> cuts, int min_gap) {
  const fluid::Grid whole(g, o);
  const Lattice lw = make_lattice(whole);
  Intersector one(lw, 0.25, min_gap);
  one.search(s);
  const auto n = whole.cells_per_axis();
  std::vector<fluid::GridBox> boxes;
  for (int a = 0; a < 3; ++a) {
    cuts[a].insert(cuts[a].begin(), 0);
    cuts[a].push_back(n[a]);
  }
  for (std::size_t i = 0; i + 1 < cuts[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < cuts[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < cuts[2].size(); ++k)
        boxes.push_back({{cuts[0][i], cuts[1][j], cuts[2][k]},
                         {cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]}});
  ThreadRanks ranks(int(boxes.size()));
  std::vector<std::vector<std::pair<double, Face>>> faces(boxes.size());
  std::vector<std::size_t> closed(boxes.size()), wrong(boxes.size()), held(boxes.size());
  std::vector<std::thread> threads;
  for (std::size_t r = 0; r < boxes.size(); ++r)
    threads.emplace_back([&, r] {
      const fluid::Grid grid(g, o, boxes[r]);
      const Lattice l = make_lattice(grid, true);
      ThreadRanks::Rank rank(ranks, int(r));
      Intersector x(l, 0.25, min_gap, &rank);
      x.search(s);
      closed[r] = x.closed_cells();
      const auto c = l.cells();
      for (int k = 0; k < c[2]; ++k)
        for (int j = 0; j < c[1]; ++j)
          for (int i = 0; i < c[0]; ++i) {
            const auto gc = global_cell(l, l.index(i, j, k));
            ++held[r];
            wrong[r] += x.active()[l.index(i, j, k)] != one.active()[lw.index(gc[0], gc[1], gc[2])];
          }
      for (std::size_t m = 0; m < x.interface_faces().size(); ++m)
        faces[r].push_back({x.global_order()[m], face_of(l, x.interface_faces()[m])});
    });
  for (auto& t : threads) t.join();
  std::vector<std::pair<double, Face>> all;
  for (std::size_t r = 0; r < boxes.size(); ++r) {
    EXPECT_EQ(wrong[r], 0u) << "rank " << r << " of " << boxes.size() << ": flags differ";
    EXPECT_GT(held[r], grid_cells(boxes[r], n)) << "rank " << r << ": no margin";
    EXPECT_EQ(closed[r], one.closed_cells()) << "rank " << r;
    all.insert(all.end(), faces[r].begin(), faces[r].end());
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  ASSERT_EQ(all.size(), one.interface_faces().size());
  for (std::size_t m = 0; m < all.size(); ++m)
    EXPECT_EQ(all[m].second, face_of(lw, one.interface_faces()[m])) << "face " << m;
}

} // namespace

TEST(IntersectorRanks, AxisymmetricBoxesGiveTheOneBoxFlagsAndFacesWithCracksClosed) {
  const double L = 6.0, R = 3.0;
  // Notches one (closed at min_gap 2) and four cells wide, a keyhole chamber behind a neck; the
  // cuts run through the notches and the chamber.
  Surface s;
  s.geometry = Geometry::axisymmetric;
  const std::vector<Vec3> contour = {
      {L, 0, 0},          {L, R, 0},         {4.1, R, 0},       {4.1, R - 0.5, 0},
      {4.0, R - 0.5, 0},  {4.0, R, 0},       {2.4, R, 0},       {2.4, R - 0.5, 0},
      {2.0, R - 0.5, 0},  {2.0, R, 0},       {1.13, R, 0},      {1.13, R - 0.3, 0},
      {1.3, R - 0.3, 0},  {1.3, R - 0.8, 0}, {0.8, R - 0.8, 0}, {0.8, R - 0.3, 0},
      {1.07, R - 0.3, 0}, {1.07, R, 0},      {0, R, 0},         {0, 0, 0}};
  s.x = contour;
  for (std::uint32_t k = 0; k + 1 < s.x.size(); ++k) s.faces.push_back({k, k + 1, 0});
  s.v.assign(s.x.size(), Vec3{});
  fluid::GridOptions o;
  o.min = {-2, 0};
  o.max = {8, 5};
  o.h = 0.1;
  for (const int gap : {1, 2, 4}) {
    expect_ranks_equal_one_box(Geometry::axisymmetric, o, s, {{{31, 60}, {27}, {}}}, gap);
    expect_ranks_equal_one_box(Geometry::axisymmetric, o, s, {{{10, 21, 41, 62}, {}, {}}}, gap);
  }
}

TEST(IntersectorRanks, ThreeDimensionalBoxesGiveTheOneBoxFlagsAndFaces) {
  const double R = 3.0;
  const Surface s = test::sphere_slice(R, 24, 12);
  fluid::GridOptions o;
  o.min = {-4, 0, 0};
  o.max = {4, 4, 4};
  o.h = 0.25;
  o.symmetry = {true, true};
  expect_ranks_equal_one_box(Geometry::three_d, o, s, {{{13}, {7}, {5, 11}}}, 4);
  expect_ranks_equal_one_box(Geometry::three_d, o, s, {{{4, 20}, {}, {}}}, 2);
}
