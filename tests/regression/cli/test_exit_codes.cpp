// The documented exit codes of `shockfrac run` (docs/user-guide.md 7) from the built program:
// input 1, I/O and memory 3, signals 130 and 143 with a summary; messages name path and operation.
#include "cli_cases.hpp"
#include "support/child_process.hpp"

#include <csignal>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace shockfrac;
using testing::HasSubstr;
namespace fs = std::filesystem;

namespace {
fs::path fresh(const std::string& name) {
  const auto dir = test::scratch_dir(name);
  fs::remove_all(dir);
  return dir;
}
nlohmann::json summary_of(const fs::path& dir) {
  return nlohmann::json::parse(std::ifstream(dir / "summary.json"));
}
} // namespace

TEST(ExitCodes, MissingCaseFileIsAnInputError) {
  const auto r = test::run_program({"run", "missing.yaml"});
  EXPECT_EQ(r.exit_code, 1); // not CLI11's 105
  EXPECT_THAT(r.err, HasSubstr("shockfrac: error:"));
  EXPECT_THAT(r.err, HasSubstr("missing.yaml"));
  EXPECT_EQ(test::run_program({"run", "--no-such-option"}).exit_code, 1);
  EXPECT_EQ(test::run_program({"--help"}).exit_code, 0);
}

TEST(ExitCodes, UnwritableOutputFolderIsAnIOError) {
  const auto c = test::water_1d("unwritable", 20, "0.1 us");
  const auto dir = fresh("cli_unwritable");
  fs::create_directories(dir);
  std::ofstream(dir / "plain") << "a file, not a folder";
  const auto r =
      test::run_program({"run", c.string(), "--quiet", "--out", (dir / "plain/out").string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("cannot create the folder '" + (dir / "plain/out").string()));
  EXPECT_THAT(r.err, testing::Not(HasSubstr("internal error")));
  const auto proc = test::run_program({"run", c.string(), "--quiet", "--out", "/proc/shockfrac"});
  EXPECT_EQ(proc.exit_code, 3) << proc.err;
  EXPECT_THAT(proc.err, HasSubstr("/proc/shockfrac"));
}

TEST(ExitCodes, FullDiskIsAnIOError) {
  const auto c = test::water_1d("full_disk", 20, "0.1 us");
  const auto dir = fresh("cli_full_disk");
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "case.resolved.yaml.partial");
  const auto r = test::run_program({"run", c.string(), "--quiet", "--out", dir.string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("writing '" + (dir / "case.resolved.yaml.partial").string()));
  EXPECT_THAT(r.err, HasSubstr("No space left on device"));
}

TEST(ExitCodes, MemoryPreflightRefusesAndForceOverrides) {
  const auto c = test::water_1d("preflight", 2000, "0.1 us");
  const auto dir = fresh("cli_preflight");
  const test::ChildOptions tiny{{{"SHOCKFRAC_FAKE_AVAILABLE_MEMORY", "0.1MB"}}};
  const auto r = test::run_program({"run", c.string(), "--quiet", "--out", dir.string()}, tiny);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("0 MB are available (SHOCKFRAC_FAKE_AVAILABLE_MEMORY)"));
  EXPECT_THAT(r.err, HasSubstr("fluid.grid.h"));
  EXPECT_THAT(r.err, HasSubstr("--force"));
  EXPECT_FALSE(fs::exists(dir)) << "refused before anything was written";
  const auto forced =
      test::run_program({"run", c.string(), "--quiet", "--force", "--out", dir.string()}, tiny);
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  const auto plenty =
      test::run_program({"run", c.string(), "--quiet", "--overwrite", "--out", dir.string()},
                        {{{"SHOCKFRAC_FAKE_AVAILABLE_MEMORY", "100GB"}}});
  EXPECT_EQ(plenty.exit_code, 0) << plenty.err;
}

TEST(ExitCodes, SignalsStopTheRunWithASummary) {
  // 20,000 cells to 1 ms: minutes of steps, stopped after the first outputs are written.
  const auto c = test::water_1d("signal", 20000, "1000 us");
  for (const int signal : {SIGTERM, SIGINT}) {
    const auto dir = fresh(signal == SIGTERM ? "cli_sigterm" : "cli_sigint");
    test::ChildOptions o;
    o.signal = signal;
    o.ready = [&] { return fs::exists(dir / "fields/fluid.pvd"); };
    const auto r = test::run_program({"run", c.string(), "--quiet", "--out", dir.string()}, o);
    EXPECT_EQ(r.exit_code, 128 + signal) << r.err;
    ASSERT_TRUE(fs::exists(dir / "summary.json")) << r.err;
    const auto s = summary_of(dir);
    EXPECT_EQ(s["status"], "interrupted");
    EXPECT_LT(s["time"]["reached"].get<double>(), 1e-3);
    EXPECT_THAT(r.err, HasSubstr(signal == SIGTERM ? "SIGTERM" : "SIGINT"));
  }
}

TEST(ExitCodes, NumericalStopIsFourWithAFailedSummary) {
  // Water pulled apart at 8 km/s without a cavitation model: p + p_inf < 0 in the first steps.
  const auto c = test::write_case("numerical_stop", R"(
name: numerical_stop
geometry: 1d
time: {end: 2 us, cfl: 1}
fluid:
  grid: {min: [-5 mm], max: [5 mm], h: 0.05 mm}
  cavitation: {model: none}
  initial: {type: riemann, x0: 0 mm, left: {rho: 1000 kg/m3, u: -4000 m/s, p: 0.1 MPa},
            right: {rho: 1000 kg/m3, u: 4000 m/s, p: 0.1 MPa}}
output: {every: 1 us}
)");
  const auto dir = fresh("cli_numerical_stop");
  const auto r = test::run_program({"run", c.string(), "--quiet", "--out", dir.string()});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("p + p_inf"));
  EXPECT_EQ(summary_of(dir)["status"], "failed");
}
