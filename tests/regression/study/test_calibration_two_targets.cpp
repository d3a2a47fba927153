// Two-target calibration (physics.md 6.7) on a tiny solid-only cylinder (4 x 4 mm, h = 0.1 mm,
// 3 us shots): a synthetic experiment at s = 3, alpha = 5e-6 fractures first in shot 3; the
// calibration over a coarse scan finds a set that fractures in shot 3 near the same place and
// not in one shot, writes the table for the map, and a second invocation reuses every run.
#include "io/case.hpp"
#include "run/driver.hpp"
#include "study/calibration.hpp"
#include "support/study_host.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_cylinder.hpp"

#include <algorithm>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

run::RunResult run_once(const fs::path& case_file, const fs::path& dir,
                        const std::vector<std::string>& set) {
  run::RunControl control;
  control.out_dir = dir;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  return run::run_case(io::load_case(case_file, set), control);
}

struct BatchCounts {
  int completed = 0, skipped = 0, failed = 0, batches = 0;
};

BatchCounts count_batches(const fs::path& log) {
  std::ifstream lines(log);
  BatchCounts n;
  for (std::string line; std::getline(lines, line);) {
    int c = 0, s = 0, f = 0;
    if (std::sscanf(line.c_str(), "study: %d completed, %d skipped (unchanged), %d failed", &c, &s,
                    &f) == 3)
      n.completed += c, n.skipped += s, n.failed += f, ++n.batches;
  }
  return n;
}

} // namespace

TEST(TwoTargetCalibration, FindsASetThatFracturesInTheMeasuredShotOnATinyCylinder) {
  const fs::path root = test::scratch_dir("two_target_tiny");
  fs::remove_all(root);
  test::write_tiny_cylinder_case(root);
  const auto truth = run_once(root / "case.yaml", root / "truth",
                              {"solid.damage.s=3.0", "solid.damage.alpha=5e-6",
                               "shots={count: 6, stop_at_fracture: true}"});
  ASSERT_TRUE(truth.completed) << truth.message;
  ASSERT_EQ(truth.summary["fracture"]["first_shot"], 3);
  const double target = truth.summary["fracture"]["location_x"].get<double>();

  study::CalibrationOptions o;
  o.base = root / "case.yaml";
  o.target = target;
  o.target_shots = 3;
  o.max_shots = 4;
  o.s_min = 2.5, o.s_max = 3.5, o.s_points = 2;
  o.alpha_min = 2.5e-6, o.alpha_max = 1e-5, o.alpha_points = 2;
  o.iterations = 2;
  o.dir = root / "out";
  o.jobs = 2;
  // The map's arguments are recorded (test_plot_units.cpp draws one): python is slow to start.
  auto host = test::study_host();
  std::vector<std::string> map_arguments;
  host.plot = [&](const std::string&, const std::vector<std::string>& arguments) {
    map_arguments = arguments;
    return true;
  };
  std::FILE* log = std::fopen((root / "log.txt").c_str(), "w");
  const auto r = study::calibrate(o, host, log);
  std::fclose(log);

  EXPECT_FALSE(r.length_searched); // a local case: no l
  ASSERT_TRUE(r.best.first_shot.has_value());
  EXPECT_EQ(*r.best.first_shot, 3);
  EXPECT_EQ(r.shots_residual, 0);
  EXPECT_LT(std::abs(r.residual), o.location_tolerance)
      << "best s = " << r.best.s << ", alpha = " << r.best.alpha;
  // The scan alone is worse: its 4 sets miss a shot or fracture in one shot.
  EXPECT_GT(r.samples.size(), 4u);
  // A single shot at the best set does not fracture.
  const auto single = run_once(root / "case.yaml", root / "single",
                               {fmt::format("solid.damage.s={:.17g}", r.best.s),
                                fmt::format("solid.damage.alpha={:.17g}", r.best.alpha)});
  ASSERT_TRUE(single.completed) << single.message;
  EXPECT_FALSE(single.summary["fracture"]["occurred"].get<bool>());
  // The map: one row per set run, with its shots to fracture, and the plot.
  std::ifstream csv(r.csv);
  int rows = -1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, static_cast<int>(r.samples.size()));
  const auto shots = std::find(map_arguments.begin(), map_arguments.end(), "--shots");
  ASSERT_NE(shots, map_arguments.end());
  EXPECT_EQ(*(shots + 1), "3");
  const auto first = count_batches(root / "log.txt");
  EXPECT_EQ(first.completed, static_cast<int>(r.samples.size()));

  // Resumed: every run is reused, none completed anew.
  std::FILE* again = std::fopen((root / "log2.txt").c_str(), "w");
  const auto r2 = study::calibrate(o, host, again);
  std::fclose(again);
  EXPECT_EQ(r2.best.s, r.best.s);
  EXPECT_EQ(r2.best.alpha, r.best.alpha);
  const auto second = count_batches(root / "log2.txt");
  EXPECT_EQ(second.batches, first.batches);
  EXPECT_EQ(second.completed, 0);
  EXPECT_EQ(second.failed, 0);
  EXPECT_EQ(second.skipped, static_cast<int>(r.samples.size()));
}
