// What the fuzz tests (tests/regression/fuzz) found in io and waveform, one test each: repeated
// keys, a file that is not a map, blocks made by --set, impossible paths, traces out of range.
#include "core/error.hpp"
#include "io/case.hpp"
#include "io/study_file.hpp"
#include "support/temp_dir.hpp"
#include "waveform/trace.hpp"

#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace shockfrac;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

std::string error_of(const std::string& yaml, std::vector<std::string> overrides = {}) {
  try {
    io::parse_case(yaml, "case.yaml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = test::scratch_dir("fuzz_findings");
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

} // namespace

// yaml-cpp keeps both entries of a repeated key and finds the first: the second was ignored.
TEST(FuzzFindings, ARepeatedKeyIsRefusedWithBothLines) {
  EXPECT_THAT(error_of("geometry: 1d\ntime: {end: 1 us}\nname: a\ntime: {end: 2 us}\n"),
              HasSubstr("case.yaml:4: time: the key is given twice (first on line 2)"));
  EXPECT_THAT(error_of("geometry: 1d\ntime: {end: 1 us, end: 2 us}\n"),
              HasSubstr("case.yaml:2: time.end: the key is given twice (first on line 2)"));
}

TEST(FuzzFindings, AFileThatIsNotAMapNamesItsLineAndWhatItIs) {
  EXPECT_THAT(error_of("\n- name: a\n- geometry: 1d\n"),
              HasSubstr("case.yaml:2: expected a map of keys at the top level"));
  EXPECT_THAT(error_of("\n- a\n"), HasSubstr("got a list"));
  EXPECT_THAT(error_of("just words\n"), HasSubstr("got the single value 'just words'"));
}

// A block that only exists because --set wrote below it had no line to name.
TEST(FuzzFindings, AnUnknownBlockMadeBySetNamesTheAssignment) {
  EXPECT_THAT(error_of("geometry: 1d\n", {"sollid.h=1 mm"}),
              HasSubstr("(--set sollid.h=1 mm): sollid: unknown key 'sollid'"));
}

// A name too long for the file system threw std::filesystem::filesystem_error.
TEST(FuzzFindings, AnImpossiblePathIsNoFile) {
  const std::string long_name(5000, 'x');
  EXPECT_THAT(error_of("geometry: 1d\nshock: {waveform: {trace: " + long_name + "}}\n"),
              HasSubstr("shock.waveform.trace: no trace file"));
  const fs::path study = write("study.yaml", "base: " + long_name + "\nvary: {time.end: [1 us]}\n");
  try {
    io::load_study(study);
    ADD_FAILURE() << "a base that cannot exist must be refused";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("study.yaml:1: base: no case file"));
  }
  // A folder is not a case file (it read as an empty case).
  EXPECT_THROW(io::load_case(study.parent_path()), InputError);
}

// 1e308 MPa overflowed to inf Pa and was read as a sample.
TEST(FuzzFindings, ATraceSampleOutOfRangeInSIIsRefusedAtItsLine) {
  const fs::path trace = write("huge.csv", "time_us,pressure_MPa\n0,0\n1,1e308\n2,0\n");
  try {
    waveform::read_trace_csv(trace.string());
    ADD_FAILURE() << "an infinite pressure must be refused";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("line 3: '1,1e308' is out of range once converted"));
  }
}

TEST(FuzzFindings, TraceUnitErrorsNameTheHeaderOrTheFirstSample) {
  const fs::path header = write("ns.csv", "# comment\ntime_ns,pressure_MPa\n0,0\n1,1\n");
  const fs::path bare = write("bare.csv", "0,0\n1,1\n");
  try {
    waveform::read_trace_csv(header.string(), {"us", ""});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ns.csv', line 2: the header gives the time unit 'ns'"));
  }
  try {
    waveform::read_trace_csv(bare.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bare.csv', line 1: no time unit"));
  }
}

// A time of 1e308 us gave a span of 1e302 s: E_p inf and a spline waveform that never finished.
TEST(FuzzFindings, ATraceSpanningMoreThanASecondIsRefusedAtItsLine) {
  const fs::path trace = write("long.csv", "time_us,pressure_MPa\n0,0\n1,10\n3,-2\n1e308,0\n");
  try {
    waveform::read_trace_csv(trace.string());
    ADD_FAILURE() << "a span of 1e302 s must be refused";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("line 5: time 1e+302 s is 1e+302 s after the first sample"));
  }
  const fs::path ms = write("ms.csv", "time_ms,pressure_MPa\n0,0\n999,1\n");
  EXPECT_EQ(waveform::read_trace_csv(ms.string()).t.size(), 2u); // 0.999 s is still a trace
}
