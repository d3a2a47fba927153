// Trace CSV reading (units, errors with line numbers) and trace-based waveforms.
#include "core/error.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/features.hpp"
#include "waveform/trace.hpp"
#include "waveform/waveform.hpp"

#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sw = shockfrac::waveform;
using ::testing::HasSubstr;

namespace {

std::string data(const char* name) {
  return std::string(SHOCKFRAC_TEST_DATA) + "/" + name;
}

std::string error_of(const std::string& path) {
  try {
    sw::read_trace_csv(path);
  } catch (const shockfrac::Error& e) {
    return e.what();
  }
  return "no error";
}

} // namespace

TEST(TraceCsv, ReadsUnitsFromTheHeader) {
  const auto s = sw::read_trace_csv(data("trace_triangle_us_MPa.csv"));
  ASSERT_EQ(s.t.size(), 4u);
  EXPECT_DOUBLE_EQ(s.t[1], 1e-6);
  EXPECT_DOUBLE_EQ(s.p[1], 10e6);
  EXPECT_DOUBLE_EQ(s.p[2], -2e6);
  const auto a4 = sw::read_trace_csv(data("sw_a4_2ns.csv"));
  EXPECT_EQ(a4.t.size(), 5001u);
  EXPECT_NEAR(a4.t.back(), 10e-6, 1e-18);
}

TEST(TraceCsv, BracketedUnitsAndCallerUnits) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto bracketed = (dir / "shockfrac_trace_bracketed.csv").string();
  std::ofstream(bracketed) << "t (ns), p [bar]\n0, 0\n10, 5\n20, 0\n";
  const auto s = sw::read_trace_csv(bracketed);
  EXPECT_DOUBLE_EQ(s.t[1], 10e-9);
  EXPECT_DOUBLE_EQ(s.p[1], 5e5);
  const auto bare = (dir / "shockfrac_trace_bare.csv").string();
  std::ofstream(bare) << "# no header\n0,0\n\n0.2, 3\n0.4,0\n"; // a trace spans at most 1 s
  EXPECT_THAT(error_of(bare), HasSubstr("no time unit"));
  const auto si = sw::read_trace_csv(bare, {"s", "Pa"});
  EXPECT_DOUBLE_EQ(si.t[1], 0.2);
  const auto scaled = sw::read_trace_csv(bare, {"ms", "kPa"});
  EXPECT_DOUBLE_EQ(scaled.t[1], 0.2e-3);
  EXPECT_DOUBLE_EQ(scaled.p[1], 3e3);
  EXPECT_THROW(sw::read_trace_csv(bare, {"min", ""}), shockfrac::InputError);
  std::filesystem::remove(bracketed);
  std::filesystem::remove(bare);
}

TEST(TraceCsv, ErrorsNameTheFileAndLine) {
  EXPECT_THAT(error_of(data("trace_nonincreasing.csv")), HasSubstr("line 4"));
  EXPECT_THAT(error_of(data("trace_nonincreasing.csv")), HasSubstr("does not increase"));
  EXPECT_THAT(error_of(data("trace_nonincreasing.csv")), HasSubstr("trace_nonincreasing.csv"));
  EXPECT_THAT(error_of(data("trace_garbage.csv")), HasSubstr("line 4"));
  EXPECT_THAT(error_of(data("trace_garbage.csv")), HasSubstr("20, abc"));
  EXPECT_THAT(error_of(data("trace_one_sample.csv")), HasSubstr("at least 2 samples, got 1"));
  EXPECT_THAT(error_of(data("trace_bad_unit.csv")), HasSubstr("line 1"));
  EXPECT_THAT(error_of(data("trace_bad_unit.csv")), HasSubstr("unknown time unit 'min'"));
  EXPECT_THAT(error_of(data("missing.csv")), HasSubstr("cannot open"));
}

TEST(TraceWaveform, TriangleWithLinearInterpolationMatchesClosedForms) {
  sw::WaveformSpec spec;
  spec.trace = data("trace_triangle_us_MPa.csv");
  spec.interpolation = sw::Interpolation::linear;
  const auto w = sw::make_waveform(spec);
  EXPECT_DOUBLE_EQ(w.duration(), 4e-6);
  EXPECT_DOUBLE_EQ(w.pressure(0.5e-6), 5e6);
  EXPECT_DOUBLE_EQ(w.pressure(2e-6), 4e6);
  ASSERT_TRUE(w.zero_crossing());
  EXPECT_NEAR(*w.zero_crossing(), (1.0 + 10.0 / 6.0) * 1e-6, 1e-18);
  // integral of a linear piece squared: h (a^2 + a b + b^2) / 3
  const double all = (1e-6 * 100 + 2e-6 * 84 + 1e-6 * 4) * 1e12 / 3;
  const double tensile = (1e-6 / 3 * 4 + 1e-6 * 4) * 1e12 / 3;
  EXPECT_NEAR(sw::pressure_squared_integral(w), all, 1e-10 * all);
  EXPECT_NEAR(sw::pressure_squared_integral(w, sw::Phase::tensile), tensile, 1e-9 * tensile);
  const auto f = sw::features(w);
  EXPECT_DOUBLE_EQ(f.p_peak, 10e6);
  EXPECT_NEAR(f.t_r, 1e-6, 1e-15);
  EXPECT_NEAR(f.p_min, -2e6, 1e-3);
  EXPECT_FALSE(f.t_r_approx);
}

TEST(TraceWaveform, SampledSwA4ReproducesTable2) {
  // The fixture was written by numpy from Eq. 22 (2 ns sampling); the spline recovers Table 2.
  sw::WaveformSpec spec;
  spec.trace = data("sw_a4_2ns.csv");
  const auto w = sw::make_waveform(spec);
  const auto f = sw::features(w);
  EXPECT_NEAR(f.p_min / 1e6, -4.96, 0.01);
  EXPECT_NEAR(f.t_r * 1e9, 88.0, 8.0);
  EXPECT_NEAR(sw::acoustic_energy(w, 9.43e-3).E_p * 1e3, 15.3, 0.01 * 15.3);
  ASSERT_TRUE(w.zero_crossing());
  EXPECT_NEAR(*w.zero_crossing(), 10e-6 / 4.8, 1e-11);
  // and agrees with the model pointwise to the spline's accuracy
  spec = {};
  spec.preset = "SW-A4";
  const auto model = sw::make_waveform(spec);
  for (int i = 0; i <= 3000; ++i) {
    const double t = i * 3.3e-9;
    EXPECT_NEAR(w.pressure(t), model.pressure(t), 2e-3 * 20e6);
  }
}

TEST(TraceWaveform, TimeOriginIsTheFirstSample) {
  sw::TraceSamples s{{1e-6, 2e-6, 3e-6, 4e-6}, {0.0, 1e6, 0.5e6, 0.0}};
  const auto w = sw::Waveform::trace(s, sw::Interpolation::linear);
  EXPECT_DOUBLE_EQ(w.duration(), 3e-6);
  EXPECT_DOUBLE_EQ(w.pressure(1e-6), 1e6);
  EXPECT_EQ(w.pressure(3.5e-6), 0.0);
  EXPECT_THROW(sw::Waveform::trace({{0.0}, {1.0}}, sw::Interpolation::spline),
               shockfrac::InputError);
  EXPECT_THROW(sw::Waveform::trace({{0.0, 0.0}, {1.0, 2.0}}, sw::Interpolation::spline),
               shockfrac::InputError);
}

// Issue 19: a trace the case named that is gone when the run reads it is an I/O error (exit 3)
// naming the path and the operation.
TEST(Trace, VanishedFileIsAnIOError) {
  const std::string path = data("missing.csv");
  try {
    sw::read_trace_csv(path);
    FAIL() << "read a missing trace";
  } catch (const shockfrac::IOError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'" + path + "': cannot open the file for reading"));
  }
}

// Issue 21: a trace in us and MPa with a header "time,pressure" was read as s and Pa (peak 0.000
// MPa, duration 8.99e+06 us) and `check` said OK. Units are now required, the forms listed.
TEST(TraceCsv, UnitsAreRequiredAndTheAcceptedFormsListed) {
  const std::string message = error_of(data("trace_no_units.csv"));
  EXPECT_THAT(message, HasSubstr("trace_no_units.csv"));
  EXPECT_THAT(message, HasSubstr("no time unit"));
  for (const char* form : {"time_us,pressure_MPa", "t [s], p [Pa]", "t (ns), p (bar)", "time_unit",
                           "pressure_unit", "s, ms, us, ns", "Pa, kPa, MPa, bar"})
    EXPECT_THAT(message, HasSubstr(form));
  const auto given = sw::read_trace_csv(data("trace_no_units.csv"), {"us", "MPa"});
  EXPECT_DOUBLE_EQ(given.t[1], 1e-6);
  EXPECT_DOUBLE_EQ(given.p[1], 20e6);
  // only one column named: the other needs its unit from the case
  const auto half = (std::filesystem::temp_directory_path() / "shockfrac_trace_half.csv").string();
  std::ofstream(half) << "time_us,pressure\n0,0\n1,20\n2,0\n";
  try {
    sw::read_trace_csv(half);
    ADD_FAILURE() << "a pressure column without a unit was accepted";
  } catch (const shockfrac::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no pressure unit"));
  }
  EXPECT_DOUBLE_EQ(sw::read_trace_csv(half, {"", "MPa"}).p[1], 20e6);
  // a header and a key that disagree are refused, not silently ranked
  try {
    sw::read_trace_csv(half, {"ns", "MPa"});
    ADD_FAILURE() << "conflicting time units were accepted";
  } catch (const shockfrac::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'us'"));
    EXPECT_THAT(e.what(), HasSubstr("'ns'"));
  }
  EXPECT_DOUBLE_EQ(sw::read_trace_csv(half, {"us", "MPa"}).t[1], 1e-6);
  std::filesystem::remove(half);
}
