// `shockfrac calibrate` from the command line: the two-target result prints both residuals,
// bad two-target options are refused naming the option, and SIGINT stops a calibration with
// the command that resumes it and exit code 130.
#include "support/child_process.hpp"
#include "support/temp_dir.hpp"
#include "support/tiny_cylinder.hpp"

#include <csignal>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace shockfrac;
using testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

fs::path tiny_case(const fs::path& root) {
  return test::write_tiny_cylinder_case(root);
}

// Without the plotting scripts (python is slow to start; test_plot_units.cpp draws the map).
test::ChildOptions no_plots() {
  test::ChildOptions o;
  o.env = {{"SHOCKFRAC_SCRIPTS", "/nonexistent"}};
  return o;
}

} // namespace

TEST(CalibrateCli, TwoTargetsPrintBothResiduals) {
  const fs::path root = test::scratch_dir("calibrate_cli");
  fs::remove_all(root);
  const auto c = tiny_case(root);
  const auto r =
      test::run_program({"calibrate", c.string(), "--target", "2.5mm", "--shots", "3",
                         "--max-shots", "4", "--s", "2.5,3.5,2", "--alpha", "2.5e-6,1e-5,2",
                         "--iterations", "0", "--jobs", "2", "--out", (root / "out").string()},
                        no_plots());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("against x = 2.5 mm after 3 shots (4 sets run"));
  EXPECT_THAT(r.out, HasSubstr("best: s = 3.5, alpha = 2.5e-06"));
  EXPECT_THAT(r.out, HasSubstr("residual -0.00"));
  EXPECT_THAT(r.out, HasSubstr("shots to fracture: 3, residual +0 shots"));
  EXPECT_THAT(r.out, HasSubstr("a single shot does not fracture"));
  EXPECT_TRUE(fs::exists(root / "out/calibration.csv"));
  EXPECT_THAT(r.out, HasSubstr("map: (none)"));
}

TEST(CalibrateCli, BadTwoTargetOptionsAreRefused) {
  const fs::path root = test::scratch_dir("calibrate_cli_bad");
  fs::remove_all(root);
  const auto c = tiny_case(root);
  const auto zero = test::run_program({"calibrate", c.string(), "--shots", "0"});
  EXPECT_EQ(zero.exit_code, 1);
  EXPECT_THAT(zero.err, HasSubstr("--shots: expected a number of shots >= 1, got 0"));
  const auto alone = test::run_program({"calibrate", c.string(), "--length", "0.05mm,0.2mm,3"});
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_THAT(alone.err, HasSubstr("--length: l is searched by the two-target calibration only"));
  const auto local =
      test::run_program({"calibrate", c.string(), "--shots", "3", "--length", "0.05mm,0.2mm,3"});
  EXPECT_EQ(local.exit_code, 1);
  EXPECT_THAT(local.err, HasSubstr("--length: the case's damage is local"));
  const auto count =
      test::run_program({"calibrate", c.string(), "--shots", "3", "--length", "0.05mm,0.2mm,two"});
  EXPECT_EQ(count.exit_code, 1);
  EXPECT_THAT(count.err, HasSubstr("--length"));
  const auto fewer = test::run_program({"calibrate", c.string(), "--shots", "3", "--max-shots", "2",
                                        "--out", (root / "out").string()});
  EXPECT_EQ(fewer.exit_code, 1);
  EXPECT_THAT(fewer.err, HasSubstr("--max-shots: expected at least --shots (3), got 2"));
}

TEST(CalibrateCli, SigintStopsTheCalibrationWithTheResumeCommand) {
  const fs::path root = test::scratch_dir("calibrate_cli_sigint");
  fs::remove_all(root);
  const auto c = tiny_case(root);
  const fs::path out = root / "out";
  test::ChildOptions o;
  o.signal = SIGINT;
  o.ready = [&] { return fs::exists(out / "scan/runs/000/case.resolved.yaml"); };
  const auto r =
      test::run_program({"calibrate", c.string(), "--set", "time.end=300 us", "--s", "3,3,1",
                         "--alpha", "2e-6,8e-6,2", "--jobs", "1", "--out", out.string()},
                        o);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_THAT(r.err, HasSubstr("calibrate: to resume (finished runs are kept): shockfrac "
                               "calibrate " +
                               c.string()));
  EXPECT_THAT(r.err, HasSubstr("--set 'time.end=300 us'"));
  EXPECT_THAT(r.err, HasSubstr("SIGINT received during the calibration's stage 'scan'"));
  std::ifstream csv(out / "scan/study.csv");
  std::string header, first, second;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  EXPECT_THAT(first, testing::StartsWith("0,interrupted,"));
  EXPECT_THAT(second, testing::StartsWith("1,not run,"));
}
