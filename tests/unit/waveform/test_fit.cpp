// Fitting Eq. 22 to a noisy synthetic trace and to target features.
#include "core/error.hpp"
#include "waveform/features.hpp"
#include "waveform/fit.hpp"
#include "waveform/waveform.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace sw = shockfrac::waveform;

namespace {

sw::TraceSamples synthetic(const sw::Eq22Params& q, double noise, unsigned seed) {
  const double T = 10e-6, p_max = 20e6, K = sw::eq22_K(q);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise * p_max);
  sw::TraceSamples s;
  for (int i = 0; i <= 10000; ++i) {
    const double t = i * 1e-9;
    s.t.push_back(t);
    s.p.push_back(p_max * sw::eq22_pbar(q, K, t / T) + n(rng));
  }
  return s;
}

} // namespace

TEST(FitTrace, RecoversParametersFromANoisyTrace) {
  for (const sw::Eq22Params q :
       {sw::Eq22Params{2.3, 5.8, 0.00217}, sw::Eq22Params{1.45, 4.6, 0.00217},
        sw::Eq22Params{3.0, 7.4, 0.004}}) {
    SCOPED_TRACE(q.alpha);
    const auto r = sw::fit_trace(synthetic(q, 0.01, 12345));
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.params.alpha, q.alpha, 0.02 * q.alpha);
    EXPECT_NEAR(r.params.beta, q.beta, 0.02 * q.beta);
    EXPECT_NEAR(r.params.t1, q.t1, 0.02 * q.t1);
    EXPECT_NEAR(r.p_max, 20e6, 0.01 * 20e6);
    EXPECT_NEAR(r.rms, 0.01, 0.001); // the residual is the noise
  }
}

TEST(FitTrace, NoTensilePhaseLeavesBetaLooseButTheFeaturesRight) {
  // For beta in [1, 2] the polynomial has no root inside (0, 1) and the tail is exp(-6
  // t_bar)-small, so 1 % noise leaves beta ill-determined (1.0-1.2 over seeds); the fitted wave
  // still matches.
  const sw::Eq22Params q{6.0, 1.0, 0.00217};
  const auto r = sw::fit_trace(synthetic(q, 0.01, 12345));
  const auto truth = sw::Waveform::model(q, 10e-6, 20e6);
  const auto fitted = sw::Waveform::model(r.params, r.duration, r.p_max);
  const double e = sw::acoustic_energy(truth, 9.43e-3).E_p;
  EXPECT_NEAR(sw::acoustic_energy(fitted, 9.43e-3).E_p, e, 0.01 * e);
  EXPECT_NEAR(sw::features(fitted).t_r, sw::features(truth).t_r, 1e-9);
  EXPECT_GT(sw::features(fitted).p_min, -0.01 * 20e6);
  EXPECT_NEAR(r.params.t1, q.t1, 0.02 * q.t1);
}

TEST(FitTrace, ExactTraceWithGivenPmaxAndDuration) {
  const sw::Eq22Params q{6.0, 1.0, 0.00217};
  const auto r = sw::fit_trace(synthetic(q, 0.0, 1), {10e-6, 20e6});
  EXPECT_NEAR(r.params.alpha, 6.0, 1e-4);
  EXPECT_NEAR(r.params.beta, 1.0, 1e-4);
  EXPECT_NEAR(r.params.t1, 0.00217, 1e-7);
  EXPECT_EQ(r.p_max, 20e6);
}

TEST(FitFeatures, RecoversSwA4FromItsPublishedFeatures) {
  sw::FeatureTargets targets; // Table 2: SW-A4
  targets.p_min = -4.96e6, targets.t_r = 88e-9, targets.E_p = 15.3e-3;
  const auto r = sw::fit_features(targets);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.params.alpha, 2.3, 0.05 * 2.3);
  EXPECT_NEAR(r.params.beta, 5.8, 0.05 * 5.8);
  EXPECT_NEAR(r.params.t1, 0.00217, 0.05 * 0.00217);
  const auto w = sw::Waveform::model(r.params, 10e-6, 20e6);
  const auto f = sw::features(w);
  EXPECT_NEAR(f.p_min, -4.96e6, 1e3);
  EXPECT_NEAR(f.t_r, 88e-9, 0.1e-9);
  EXPECT_NEAR(sw::acoustic_energy(w, 9.43e-3).E_p, 15.3e-3, 1e-3 * 15.3e-3);
}

TEST(FitFeatures, ExperimentTargetsGiveTheLithotripterApproximation) {
  // physics.md 2.5: p_max 52 MPa, tensile peak -11.09 MPa, E_p 40.25 mJ (g^2-weighted), t1 fixed.
  sw::FeatureTargets targets;
  targets.p_max = 52e6, targets.p_min = -11.09e6, targets.E_p = 40.25e-3;
  targets.profile = sw::RadialProfile::lithotripter_focal;
  const auto r = sw::fit_features(targets);
  EXPECT_NEAR(r.params.alpha, 1.45, 0.03 * 1.45);
  EXPECT_NEAR(r.params.beta, 4.6, 0.03 * 4.6);
  EXPECT_EQ(r.params.t1, 0.00217);
}

TEST(FitFeatures, TooFewTargetsIsAnInputError) {
  sw::FeatureTargets targets;
  targets.p_min = -5e6;
  EXPECT_THROW(sw::fit_features(targets), shockfrac::InputError);
  targets.t_r = 90e-9; // 2 targets, 3 free parameters
  EXPECT_THROW(sw::fit_features(targets), shockfrac::InputError);
}

// Issue 21: a trace with a 1 us pre-trigger baseline, taken from its first sample, fitted with rms
// misfit 0.47 and p_max 10.4 MPa for a 36.9 MPa wave, without a warning. The misfit is above the
// warning level; from the automatic onset the fit recovers the wave.
TEST(FitTrace, ABaselineIsAPoorFitUntilTheOnsetTrimsIt) {
  sw::WaveformSpec spec;
  spec.trace = std::string(SHOCKFRAC_TEST_DATA) + "/../../cases/traces/hydrophone_example.csv";
  const auto untrimmed = sw::fit_trace(sw::load_trace(spec).samples);
  EXPECT_GT(untrimmed.rms, sw::fit_misfit_warning_level);
  spec.onset_auto = true;
  const auto r = sw::fit_trace(sw::load_trace(spec).samples);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.rms, 0.01);
  EXPECT_NEAR(r.p_max, 36.9e6, 0.01 * 36.9e6);
  EXPECT_NEAR(r.params.alpha, 1.45, 0.03 * 1.45);
  EXPECT_NEAR(r.params.beta, 4.6, 0.03 * 4.6);
  EXPECT_NEAR(r.duration, 10e-6, 1e-12);
}
