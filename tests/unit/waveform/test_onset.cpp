// Trace onsets (waveform/onset.hpp): the automatic threshold on the baseline's noise, an explicit
// time, and the trimmed trace that make_waveform uses.
#include "core/error.hpp"
#include "waveform/features.hpp"
#include "waveform/onset.hpp"
#include "waveform/waveform.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sw = shockfrac::waveform;
using ::testing::HasSubstr;

namespace {

// cases/traces/hydrophone_example.csv: 1 us of 0.05 MPa rms noise, then Eq. 22 at 36.9 MPa.
const std::string example = std::string(SHOCKFRAC_TEST_DATA) + "/../../cases/traces/"
                                                               "hydrophone_example.csv";

} // namespace

TEST(TraceOnset, AutoFindsTheRiseAfterANoisyBaseline) {
  const auto s = sw::read_trace_csv(example);
  const sw::TraceOnset onset = sw::find_onset(s);
  EXPECT_TRUE(onset.automatic);
  EXPECT_NEAR(onset.time, 1e-6, 1e-12); // the last baseline sample: the wave starts at 1.000 us
  EXPECT_EQ(onset.trimmed, 200u);
  EXPECT_NEAR(onset.baseline, 1e-6, 1e-12);
  EXPECT_NEAR(onset.baseline_mean, 0.0, 0.02e6);
  EXPECT_NEAR(onset.baseline_noise, 0.05e6, 0.01e6);
  EXPECT_GT(onset.threshold, 5 * 0.04e6);
  const auto trimmed = sw::trim_to_onset(s, onset);
  EXPECT_EQ(trimmed.t.size(), s.t.size() - 200);
  EXPECT_EQ(trimmed.t.front(), onset.time);
  EXPECT_THAT(sw::describe(onset), HasSubstr("trimmed baseline: 1 us (200 samples"));
}

TEST(TraceOnset, ATraceRisingAtItsFirstSampleKeepsIt) {
  const auto s = sw::read_trace_csv(std::string(SHOCKFRAC_TEST_DATA) + "/sw_a4_2ns.csv");
  const sw::TraceOnset onset = sw::find_onset(s);
  EXPECT_EQ(onset.trimmed, 0u);
  EXPECT_EQ(onset.time, 0.0);
  EXPECT_THAT(sw::describe(onset), HasSubstr("no baseline trimmed"));
  EXPECT_THROW(sw::find_onset({{0.0, 1.0}, {0.0, -1.0}}), shockfrac::InputError);
}

TEST(TraceOnset, AnExplicitTimeIsInterpolated) {
  const sw::TraceSamples s{{0.0, 1e-6, 2e-6, 3e-6}, {0.0, 2e6, 10e6, 0.0}};
  const sw::TraceOnset onset = sw::onset_at(s, 0.5e-6);
  EXPECT_FALSE(onset.automatic);
  EXPECT_EQ(onset.trimmed, 1u);
  const auto t = sw::trim_to_onset(s, onset);
  ASSERT_EQ(t.t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.t[0], 0.5e-6);
  EXPECT_DOUBLE_EQ(t.p[0], 1e6);
  EXPECT_DOUBLE_EQ(t.t[1], 1e-6);
  EXPECT_EQ(sw::trim_to_onset(s, sw::onset_at(s, 1e-6)).t.size(), 3u); // on a sample: no copy
  try {
    sw::onset_at(s, 3e-6);
    ADD_FAILURE() << "an onset at the last sample was accepted";
  } catch (const shockfrac::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("got 3 us"));
  }
}

TEST(TraceOnset, MakeWaveformStartsAtTheOnset) {
  sw::WaveformSpec spec;
  spec.trace = example;
  spec.interpolation = sw::Interpolation::linear;
  const auto untrimmed = sw::make_waveform(spec);
  EXPECT_NEAR(untrimmed.duration(), 11e-6, 1e-12);
  spec.onset_auto = true;
  const auto w = sw::make_waveform(spec);
  EXPECT_NEAR(w.duration(), 10e-6, 1e-12);
  EXPECT_NEAR(sw::features(w).p_peak, 36.9e6, 0.3e6);
  EXPECT_LT(sw::features(w).t_r, 0.1e-6); // the rise is at t = 0 now, not after 1 us
  spec.onset_auto = false, spec.onset_time = 0.5e-6;
  EXPECT_NEAR(sw::make_waveform(spec).duration(), 10.5e-6, 1e-12);
  spec.onset_time = 20e-6;
  try {
    sw::make_waveform(spec);
    ADD_FAILURE() << "an onset after the trace was accepted";
  } catch (const shockfrac::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("hydrophone_example.csv"));
  }
}
