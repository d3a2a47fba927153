// A folder that holds a run which never finished (issue 21): stopped by SIGINT (summary status
// interrupted) or with no summary at all, it is replaced without --overwrite; a finished run's
// folder is still refused.
#include "cli_cases.hpp"
#include "support/child_process.hpp"

#include <csignal>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace shockfrac;
using testing::HasSubstr;
namespace fs = std::filesystem;

TEST(UnfinishedRunFolder, IsReplacedWithoutOverwriteAFinishedOneIsNot) {
  const auto dir = test::scratch_dir("cli_unfinished");
  fs::remove_all(dir);
  const auto slow = test::water_1d("unfinished_slow", 20000, "1000 us");
  const auto quick = test::water_1d("unfinished_quick", 20, "0.1 us");
  test::ChildOptions o;
  o.signal = SIGINT;
  o.ready = [&] { return fs::exists(dir / "fields/fluid.pvd"); };
  const auto stopped =
      test::run_program({"run", slow.string(), "--quiet", "--out", dir.string()}, o);
  ASSERT_EQ(stopped.exit_code, 130) << stopped.err;
  ASSERT_EQ(nlohmann::json::parse(std::ifstream(dir / "summary.json"))["status"], "interrupted");

  // The interrupted run's folder: replaced.
  const auto replaced =
      test::run_program({"run", quick.string(), "--quiet", "--out", dir.string()});
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "summary.json"))["status"], "completed");

  // A finished run: refused without --overwrite.
  const auto refused = test::run_program({"run", quick.string(), "--quiet", "--out", dir.string()});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.err, HasSubstr("already holds a run"));

  // A run that left no summary (killed): replaced.
  fs::remove(dir / "summary.json");
  ASSERT_TRUE(fs::exists(dir / "case.resolved.yaml"));
  const auto again = test::run_program({"run", quick.string(), "--quiet", "--out", dir.string()});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}
