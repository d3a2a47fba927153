// Issue 21 items 1 and 3 in the case file: a trace's units and onset keys, --set paths taken from
// the current folder, and --set value errors that name the assignment.
#include "core/error.hpp"
#include "io/case.hpp"
#include "support/temp_dir.hpp"

#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace shockfrac;
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

const std::string data_dir = SHOCKFRAC_TEST_DATA;

std::string error_of(const std::string& yaml, std::vector<std::string> overrides = {}) {
  try {
    io::parse_case(yaml, "case.yaml", overrides, data_dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string shock(const std::string& waveform) {
  return "geometry: 1d\nshock:\n  waveform: " + waveform + "\n";
}

// Changes the current folder for one test.
struct InFolder {
  explicit InFolder(const fs::path& dir) : previous(fs::current_path()) { fs::current_path(dir); }
  ~InFolder() { fs::current_path(previous); }
  fs::path previous;
};

} // namespace

// Why: "a hydrophone trace without units in its header is read silently as seconds and pascals".
TEST(CaseTrace, ATraceWithoutUnitsIsRefusedAtItsKey) {
  const std::string message = error_of(shock("{trace: trace_no_units.csv}"));
  EXPECT_THAT(message, HasSubstr("case.yaml:3: shock.waveform.trace:"));
  EXPECT_THAT(message, HasSubstr("no time unit"));
  EXPECT_THAT(message, HasSubstr("time_us,pressure_MPa"));
  const auto c =
      io::parse_case(shock("{trace: trace_no_units.csv, time_unit: us, pressure_unit: MPa}"),
                     "case.yaml", {}, data_dir);
  EXPECT_EQ(c.shock->waveform.trace_time_unit, "us");
  EXPECT_THAT(io::resolved_case_yaml(c), HasSubstr("time_unit: us"));
}

TEST(CaseTrace, OnsetIsAutoOrATime) {
  const auto a = io::parse_case(shock("{trace: trace_triangle_us_MPa.csv, onset: auto}"),
                                "case.yaml", {}, data_dir);
  EXPECT_TRUE(a.shock->waveform.onset_auto);
  EXPECT_THAT(io::resolved_case_yaml(a), HasSubstr("onset: auto"));
  const auto t = io::parse_case(shock("{trace: trace_triangle_us_MPa.csv, onset: 0.5 us}"),
                                "case.yaml", {}, data_dir);
  ASSERT_TRUE(t.shock->waveform.onset_time);
  EXPECT_DOUBLE_EQ(*t.shock->waveform.onset_time, 0.5e-6);
  const std::string back = io::resolved_case_yaml(t);
  EXPECT_EQ(io::resolved_case_yaml(io::parse_case(back, "r", {}, data_dir)), back);
  EXPECT_THAT(error_of(shock("{trace: trace_triangle_us_MPa.csv, onset: soon}")),
              HasSubstr("shock.waveform.onset: expected auto or a time of the trace"));
  EXPECT_THAT(error_of(shock("{trace: trace_triangle_us_MPa.csv, onset: 9 us}")),
              HasSubstr("shock.waveform.onset:"));
  EXPECT_THAT(error_of(shock("{preset: SW-A4, onset: auto}")),
              HasSubstr("shock.waveform.onset: only a trace has an onset"));
}

// Why: "--set value errors point at CASE.yaml:1".
TEST(CaseSet, ValueErrorsNameTheAssignment) {
  const std::string yaml = "geometry: 1d\nfluid:\n  grid: {min: [0 mm], max: [1 mm]}\n";
  EXPECT_THAT(error_of(yaml, {"fluid.grid.h=-1 mm"}),
              HasSubstr("(--set fluid.grid.h=-1 mm): fluid.grid.h: expected a positive spacing"));
  EXPECT_THAT(error_of(yaml, {"fluid.grid.h=-1 mm"}), Not(HasSubstr("case.yaml:1")));
  EXPECT_THAT(error_of(yaml, {"time.end=soon"}), HasSubstr("(--set time.end=soon): time.end"));
  EXPECT_THAT(error_of(yaml, {"fluid.grid={h: 0}"}),
              HasSubstr("(--set fluid.grid={h: 0}): fluid.grid"));
  // a value in the file itself is still located by its line
  EXPECT_THAT(error_of(yaml + "time: {end: -1 us}\n", {"fluid.grid.h=0.1 mm"}),
              HasSubstr("case.yaml:4: time.end"));
}

// Why: "--set paths are taken relative to the case file, not the current folder".
TEST(CaseSet, PathsAreRelativeToTheCurrentFolder) {
  const fs::path dir = test::scratch_dir("set_paths");
  fs::remove_all(dir);
  fs::create_directories(dir / "cases");
  fs::copy_file(data_dir + "/trace_triangle_us_MPa.csv", dir / "measured.csv");
  std::ofstream(dir / "cases" / "c.yaml") << shock("{preset: SW-A4}");
  InFolder here(dir);
  const auto c = io::load_case(fs::path("cases") / "c.yaml",
                               std::vector<std::string>{"shock.waveform={trace: measured.csv}"});
  EXPECT_EQ(fs::path(c.shock->waveform.trace), (dir / "measured.csv").lexically_normal());
  const auto d = io::load_case(
      fs::path("cases") / "c.yaml",
      std::vector<std::string>{"shock.waveform.preset=", "shock.waveform.trace=measured.csv"});
  EXPECT_EQ(fs::path(d.shock->waveform.trace), (dir / "measured.csv").lexically_normal());
  // a path inside the case file stays relative to the case file
  std::ofstream(dir / "cases" / "in_file.yaml") << shock("{trace: ../measured.csv}");
  EXPECT_EQ(fs::path(io::load_case(dir / "cases" / "in_file.yaml").shock->waveform.trace),
            (dir / "measured.csv").lexically_normal());
}
