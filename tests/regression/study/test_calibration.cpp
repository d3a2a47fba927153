// Calibration on a synthetic target: the fracture location of a coarse solid-only run at a known
// (s, alpha) is recovered by a pair that reproduces it within one element size.
#include "core/error.hpp"
#include "io/case.hpp"
#include "run/driver.hpp"
#include "study/calibration.hpp"
#include "support/study_host.hpp"
#include "support/temp_dir.hpp"

#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

using namespace shockfrac;
namespace fs = std::filesystem;

TEST(Calibration, RecoversASyntheticTargetWithinOneElement) {
  const fs::path root = shockfrac::test::scratch_dir("calibration");
  fs::remove_all(root);
  fs::create_directories(root);
  const double h = 0.1e-3;
  std::ofstream(root / "case.yaml") << R"(name: calib
geometry: axisymmetric
time: {end: 4 us}
solid:
  h: 0.1 mm
  damage: {regularization: {type: local}}
  load: {faces: proximal, waveform: {preset: em-lithotripter, scale: 1.7, truncate_tensile: true}}
output: {every: 0 us}
)";
  // The synthetic experiment: s = 3.0, alpha = 5e-6 (off the scan's grid).
  run::RunControl control;
  control.out_dir = root / "truth";
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  const std::vector<std::string> truth_set{"solid.damage.s=3.0", "solid.damage.alpha=5e-6"};
  const auto truth = run::run_case(io::load_case(root / "case.yaml", truth_set), control);
  ASSERT_TRUE(truth.summary["fracture"]["occurred"].get<bool>());
  const double target = truth.summary["fracture"]["location_x"].get<double>();

  study::CalibrationOptions o;
  o.base = root / "case.yaml";
  o.target = target;
  o.s_min = 2.5;
  o.s_max = 4.5;
  o.s_points = 3;
  o.alpha_min = 2e-6;
  o.alpha_max = 8e-6;
  o.alpha_points = 3;
  o.iterations = 4;
  o.dir = root / "out";
  o.jobs = 2;
  std::FILE* log = std::fopen((root / "log.txt").c_str(), "w");
  const auto r = study::calibrate(o, test::study_host(), log);
  std::fclose(log);

  EXPECT_TRUE(r.bracketed);
  ASSERT_TRUE(r.best.location.has_value());
  EXPECT_LT(std::abs(*r.best.location - target), h)
      << "best s = " << r.best.s << ", alpha = " << r.best.alpha;
  // The problem is sensitive enough for this to mean something: some scanned pairs miss by more.
  double worst = 0;
  for (const auto& s : r.samples)
    if (s.location) worst = std::max(worst, std::abs(*s.location - target));
  EXPECT_GT(worst, h);
  EXPECT_EQ(r.samples.size(), 9u + 4u * r.ridge.size());
  EXPECT_TRUE(fs::exists(r.csv));
  // Resumable: a second calibration reuses every run.
  std::FILE* again = std::fopen((root / "log2.txt").c_str(), "w");
  const auto r2 = study::calibrate(o, test::study_host(), again);
  std::fclose(again);
  EXPECT_EQ(r2.best.s, r.best.s);
  EXPECT_EQ(r2.best.alpha, r.best.alpha);
  // ... every one of them: each batch's closing line counts its runs, none completed anew.
  std::ifstream lines(root / "log2.txt");
  int completed = 0, skipped = 0, failed = 0, batches = 0;
  for (std::string line; std::getline(lines, line);) {
    int c = 0, s = 0, f = 0;
    if (std::sscanf(line.c_str(), "study: %d completed, %d skipped (unchanged), %d failed", &c, &s,
                    &f) == 3)
      completed += c, skipped += s, failed += f, ++batches;
  }
  EXPECT_GT(batches, 1);
  EXPECT_EQ(completed, 0);
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(skipped, int(r.samples.size()));
  EXPECT_EQ(r2.samples.size(), r.samples.size());
}
