// Issue 21 item 3: a run copies its trace into the run folder and its case.resolved.yaml refers to
// the copy, so the resolved case runs again (moved, with the original trace gone, or in place);
// the log reports the trace's onset and trimmed baseline.
#include "io/case.hpp"
#include "run/case_report.hpp"
#include "run/case_warnings.hpp"
#include "run/driver.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

run::RunResult run_into(const io::CaseOptions& options, const fs::path& out, bool overwrite) {
  run::RunControl control;
  control.out_dir = out;
  control.overwrite = overwrite;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  return run::run_case(options, control);
}

} // namespace

// Why: "case.resolved.yaml of a trace-driven run cannot be run again (no trace file
// '.../trace_run/trace_trim.csv')".
TEST(RunInputs, TheResolvedCaseOfATraceRunRunsAgain) {
  const fs::path dir = test::scratch_dir("run_inputs");
  fs::remove_all(dir);
  fs::create_directories(dir / "cases");
  fs::create_directories(dir / "traces");
  fs::copy_file(fs::path(SHOCKFRAC_TEST_DATA) / "trace_triangle_us_MPa.csv",
                dir / "traces" / "trace_trim.csv");
  std::ofstream(dir / "cases" / "trace_run.yaml") << R"(name: trace_run
geometry: 1d
time: {end: 0.05 us}
fluid:
  grid: {min: [-1 mm], max: [1 mm], h: 0.05 mm}
shock:
  waveform: {trace: ../traces/trace_trim.csv, interpolation: linear, onset: auto}
  front: -0.5 mm
output: {every: 0 us}
)";
  const auto first =
      run_into(io::load_case(dir / "cases" / "trace_run.yaml"), dir / "trace_run", false);
  ASSERT_TRUE(first.completed) << first.message;
  EXPECT_TRUE(fs::exists(dir / "trace_run" / "inputs" / "trace_trim.csv"));
  const std::string resolved = read(dir / "trace_run" / "case.resolved.yaml");
  EXPECT_NE(resolved.find("trace: inputs/trace_trim.csv"), std::string::npos) << resolved;
  EXPECT_NE(read(dir / "trace_run" / "log.txt").find("onset at t = 0 us of the trace (auto"),
            std::string::npos);

  // The run folder moved and the original trace gone: the resolved case still runs.
  fs::rename(dir / "trace_run", dir / "moved");
  fs::remove_all(dir / "traces");
  const auto again = io::load_case(dir / "moved" / "case.resolved.yaml");
  const auto second = run_into(again, dir / "rerun", false);
  ASSERT_TRUE(second.completed) << second.message;
  EXPECT_EQ(read(dir / "rerun" / "case.resolved.yaml"), resolved);
  EXPECT_EQ(second.summary["time"]["steps"], first.summary["time"]["steps"]);
  // and in place, replacing the run whose inputs it reads
  const auto third = run_into(again, dir / "moved", true);
  ASSERT_TRUE(third.completed) << third.message;
  EXPECT_TRUE(fs::exists(dir / "moved" / "inputs" / "trace_trim.csv"));
}

// `check` (case_report, case_warnings): a trace with a 1 us baseline and no onset is warned about;
// with onset: auto the report gives the onset and the trimmed baseline.
TEST(RunInputs, CheckReportsTheOnsetAndWarnsOfAnUntrimmedBaseline) {
  const std::string yaml = R"(geometry: 1d
time: {end: 0.05 us}
fluid:
  grid: {min: [-20 mm], max: [1 mm], h: 0.05 mm}
shock: {waveform: {trace: traces/hydrophone_example.csv}, front: -0.5 mm}
)";
  const fs::path cases = fs::path(SHOCKFRAC_TEST_DATA) / ".." / ".." / "cases";
  const auto plain = io::parse_case(yaml, "c.yaml", {}, cases);
  const auto warnings = run::case_warnings(plain);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("rises 1 us after its first sample"), std::string::npos);
  EXPECT_NE(warnings[0].find("shock.waveform.onset: auto"), std::string::npos);
  const auto trimmed =
      io::parse_case(yaml, "c.yaml", std::vector<std::string>{"shock.waveform.onset=auto"}, cases);
  for (const auto& w : run::case_warnings(trimmed)) EXPECT_EQ(w.find("onset"), std::string::npos);
  EXPECT_NE(run::case_report(trimmed).find("trimmed baseline: 1 us (200 samples"),
            std::string::npos);
}

// A front sampled in one step (0 to 40 MPa between two samples) makes the cubic spline ring
// beyond the samples' range: `check` says so, and says nothing with interpolation: linear.
TEST(RunInputs, CheckWarnsOfASplineOvershootingTheSamples) {
  const fs::path dir = test::scratch_dir("trace_overshoot");
  fs::create_directories(dir);
  std::ofstream(dir / "step.csv") << "time_us,pressure_MPa\n0,0\n0.1,0\n0.2,0\n0.3,40\n0.4,40\n"
                                     "0.5,40\n0.6,0\n0.7,0\n0.8,0\n";
  const std::string yaml = R"(geometry: 1d
time: {end: 0.05 us}
fluid:
  grid: {min: [-20 mm], max: [1 mm], h: 0.05 mm}
shock: {waveform: {trace: step.csv, onset: 0 us}, front: -0.5 mm}
)";
  const auto spline = run::case_warnings(io::parse_case(yaml, "c.yaml", {}, dir));
  ASSERT_EQ(spline.size(), 1u);
  EXPECT_NE(spline[0].find("step.csv': the spline through the samples overshoots their range by"),
            std::string::npos)
      << spline[0];
  EXPECT_NE(spline[0].find("shock.waveform.interpolation: linear"), std::string::npos);
  const auto linear = run::case_warnings(io::parse_case(
      yaml, "c.yaml", std::vector<std::string>{"shock.waveform.interpolation=linear"}, dir));
  EXPECT_TRUE(linear.empty());
}
