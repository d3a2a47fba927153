// Eq. 22-25 and Eq. 20 against the published Table 2 and the em-lithotripter figures (physics.md
// 2.4-2.5), plus modifiers (scaling, truncation) and the preset magnitude series.
#include "core/error.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/features.hpp"
#include "waveform/presets.hpp"
#include "waveform/waveform.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace sw = shockfrac::waveform;

namespace {

struct Row {
  const char* name;
  double alpha, beta, K, p_min_MPa, t_r_ns, E_p_mJ;
};

// physics.md 2.4, Table 2 (published values).
constexpr Row table2[] = {
    {"SW-A1", 6.0, 1.0, 1.09, 0.0, 94, 15.3},   {"SW-A2", 2.25, 4.0, 1.08, -1.83, 91, 15.3},
    {"SW-A3", 2.0, 4.8, 1.09, -3.59, 91, 15.3}, {"SW-A4", 2.3, 5.8, 1.10, -4.96, 88, 15.3},
    {"SW-A5", 3.0, 7.4, 1.12, -6.34, 86, 15.3},
};

constexpr double d_S3 = 9.43e-3;

sw::Waveform preset(const char* name) {
  sw::WaveformSpec spec;
  spec.preset = name;
  return sw::make_waveform(spec);
}

// Independent quadrature of p^2: composite Simpson on a graded grid (fine over the rise).
double simpson_p2(const sw::Waveform& w, bool tensile_only) {
  const auto f = [&](double t) {
    const double p = w.pressure(t);
    return tensile_only && p > 0 ? 0.0 : p * p;
  };
  const auto simpson = [&](double a, double b, int n) {
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
    return s * h / 3.0;
  };
  const double T = w.duration(), split = 0.02 * T;
  return simpson(0.0, split, 200000) + simpson(split, T, 200000);
}

} // namespace

TEST(Eq22Table2, ReproducesPublishedRows) {
  for (const auto& row : table2) {
    SCOPED_TRACE(row.name);
    const auto w = preset(row.name);
    ASSERT_TRUE(w.params());
    EXPECT_EQ(w.params()->alpha, row.alpha);
    EXPECT_EQ(w.params()->beta, row.beta);
    const auto f = sw::features(w);
    const auto e = sw::acoustic_energy(w, d_S3);
    EXPECT_NEAR(w.K(), row.K, 0.015);
    EXPECT_NEAR(f.p_min / 1e6, row.p_min_MPa, 0.01);
    EXPECT_NEAR(f.t_r * 1e9, row.t_r_ns, 8.0);
    EXPECT_NEAR(e.E_p * 1e3, row.E_p_mJ, 0.01 * row.E_p_mJ);
    EXPECT_NEAR(f.p_peak, 20e6, 1e-6 * 20e6); // K normalises the peak to p_max
  }
}

TEST(Eq22Table2, KIsTheInverseOfTheBracketMaximum) {
  for (const auto& row : table2) {
    SCOPED_TRACE(row.name);
    const sw::Eq22Params q{row.alpha, row.beta, 0.00217};
    double best = 0.0; // brute force on a 1e-7 grid of [0, 0.05] (the peak is near 0.009)
    for (int i = 0; i <= 500000; ++i) best = std::max(best, sw::eq22_bracket(q, i * 1e-7));
    EXPECT_NEAR(sw::eq22_K(q), 1.0 / best, 1e-9);
  }
}

TEST(Eq22Table2, EnergyQuadratureIsConverged) {
  for (const char* name : {"SW-A1", "SW-A4", "em-lithotripter"}) {
    SCOPED_TRACE(name);
    const auto w = preset(name);
    const double adaptive = sw::pressure_squared_integral(w);
    EXPECT_NEAR(adaptive, simpson_p2(w, false), 1e-9 * adaptive);
    const double tensile = sw::pressure_squared_integral(w, sw::Phase::tensile);
    if (tensile > 0) {
      EXPECT_NEAR(tensile, simpson_p2(w, true), 1e-7 * tensile);
    }
  }
}

TEST(EmLithotripter, PublishedFeatures) {
  const auto w = preset("em-lithotripter");
  const auto f = sw::features(w);
  EXPECT_NEAR(f.p_peak, 52e6, 1.0);
  EXPECT_NEAR(f.p_min / 1e6, -11.09, 0.01);
  const auto weighted = sw::acoustic_energy(w, d_S3, sw::RadialProfile::lithotripter_focal);
  EXPECT_NEAR(weighted.E_p * 1e3, 40.25, 0.01 * 40.25);
  const auto planar = sw::acoustic_energy(w, d_S3);
  EXPECT_NEAR(planar.E_p * 1e3, 118.0, 0.01 * 118.0);
  EXPECT_LT(weighted.weighted_area, weighted.area);
  EXPECT_DOUBLE_EQ(planar.area, M_PI * d_S3 * d_S3 / 4);
}

// Eq. 24 maximises (1 - exp(-t/t1)) exp(-(alpha + beta) t): it replaces the polynomial
// P = (beta - 1) t^2 - beta t + 1 by exp(-beta t), i.e. drops c2 t^2 from ln P = -beta t + c2 t^2
// + O(t^3), c2 = beta - 1 - beta^2 / 2 (t in units of T). With S = alpha + beta and
// A(t) = ln(1 - exp(-t/t1)), both maxima solve A' = S (Eq. 24) and A' = S - 2 c2 t (Eq. 25), and
// A'' = -S (S + 1/t1) at Eq. 24's root; so, to first order, t_24 - t_25 = -2 c2 t_r / (S (S +
// 1/t1)): 0.63 % for SW-A4 (c2 = -12.0), 0.03 % for SW-A1 (c2 = -0.5). The next-order remainder
// measures at most 0.031 % of t_r (SW-A5: 0.887 % against 0.856 %); asserted within 0.05 %.
TEST(Eq22RiseTime, ApproximationEq24CloseToEq25) {
  for (const auto& name : sw::preset_names()) {
    SCOPED_TRACE(name);
    const sw::Waveform w = preset(name.c_str());
    const auto f = sw::features(w);
    ASSERT_TRUE(f.t_r_approx);
    ASSERT_TRUE(w.params());
    const auto& q = *w.params();
    const double S = q.alpha + q.beta, c2 = q.beta - 1 - 0.5 * q.beta * q.beta;
    const double predicted = -2 * c2 / (S * (S + 1 / q.t1));
    const double measured = (*f.t_r_approx - f.t_r) / f.t_r;
    std::printf("%s: Eq. 24 - Eq. 25 = %.4f %% of t_r (first-order prediction %.4f %%)\n",
                name.c_str(), 100 * measured, 100 * predicted);
    EXPECT_NEAR(measured, predicted, 5e-4);
  }
}

TEST(Eq22RiseTime, Eq25IsTheZeroOfTheDerivative) {
  const sw::Eq22Params q{2.3, 5.8, 0.00217};
  const double tr = sw::eq22_rise_time_bar(q), h = 1e-7;
  const double slope = (sw::eq22_bracket(q, tr + h) - sw::eq22_bracket(q, tr - h)) / (2 * h);
  const double scale = sw::eq22_bracket(q, tr) / tr;
  EXPECT_LT(std::abs(slope), 1e-6 * scale);
}

TEST(Eq22Shape, BetaOneHasNoTensilePhase) {
  sw::WaveformSpec spec;
  spec.alpha = 3.0, spec.beta = 1.0;
  const auto w = sw::make_waveform(spec);
  EXPECT_FALSE(w.zero_crossing());
  const auto f = sw::features(w);
  EXPECT_EQ(f.p_min, 0.0);
  for (int i = 1; i < 1000; ++i) EXPECT_GT(w.pressure(i * 1e-8), 0.0);
  EXPECT_EQ(sw::acoustic_energy(w, d_S3).E_p_tensile, 0.0);
}

TEST(Eq22Shape, ZeroCrossingIsTheRootOfThePolynomial) {
  const auto w = preset("SW-A4");
  ASSERT_TRUE(w.zero_crossing());
  EXPECT_NEAR(*w.zero_crossing(), 10e-6 / (5.8 - 1.0), 1e-18);
  EXPECT_GT(w.pressure(*w.zero_crossing() - 1e-9), 0.0);
  EXPECT_LT(w.pressure(*w.zero_crossing() + 1e-9), 0.0);
  EXPECT_EQ(w.pressure(-1e-9), 0.0);
  EXPECT_EQ(w.pressure(10e-6 + 1e-12), 0.0);
}

TEST(Modifiers, TruncationRemovesExactlyTheNegativePart) {
  const auto w = preset("SW-A4");
  sw::WaveformSpec spec;
  spec.preset = "SW-A4";
  spec.truncate_tensile = true;
  const auto cut = sw::make_waveform(spec);
  for (int i = 0; i <= 10000; ++i) {
    const double t = i * 1e-9;
    EXPECT_EQ(cut.pressure(t), std::max(w.pressure(t), 0.0));
  }
  const auto e = sw::acoustic_energy(w, d_S3), ec = sw::acoustic_energy(cut, d_S3);
  EXPECT_EQ(ec.E_p_tensile, 0.0);
  EXPECT_GT(e.E_p_tensile, 0.0);
  EXPECT_NEAR(ec.E_p, e.E_p - e.E_p_tensile, 1e-9 * e.E_p); // positive part unchanged
  EXPECT_EQ(sw::features(cut).p_min, 0.0);
}

TEST(Modifiers, ScalingScalesEnergyByTheSquare) {
  const auto w = preset("em-lithotripter");
  for (double k : {0.5, 1.25, 3.0}) {
    const auto ws = w.scaled(k);
    const auto e = sw::acoustic_energy(w, d_S3, sw::RadialProfile::lithotripter_focal);
    const auto es = sw::acoustic_energy(ws, d_S3, sw::RadialProfile::lithotripter_focal);
    EXPECT_NEAR(es.E_p, k * k * e.E_p, 1e-9 * es.E_p);
    EXPECT_NEAR(es.E_p_tensile, k * k * e.E_p_tensile, 1e-9 * es.E_p_tensile);
    EXPECT_NEAR(sw::features(ws).p_min, k * sw::features(w).p_min, 1e-6);
  }
}

TEST(Presets, MagnitudeSeriesAreTheStatedMultiples) {
  const std::pair<const char*, double> b4[] = {
      {"SW-B1", 1.5}, {"SW-B2", 1.25}, {"SW-B3", 0.75}, {"SW-B4", 0.5}};
  const std::pair<const char*, double> b1[] = {
      {"SW-B5", 1.5}, {"SW-B6", 1.25}, {"SW-B7", 0.75}, {"SW-B8", 0.5}};
  const auto check = [](const char* base_name, const auto& list) {
    const auto base = preset(base_name);
    for (const auto& [name, k] : list) {
      SCOPED_TRACE(name);
      const auto w = preset(name);
      for (int i = 0; i <= 2000; ++i) {
        const double t = i * 5e-9;
        EXPECT_NEAR(w.pressure(t), k * base.pressure(t), 1e-9 * 20e6);
      }
      EXPECT_NEAR(sw::features(w).p_peak, k * 20e6, 1.0);
    }
  };
  check("SW-A4", b4);
  check("SW-A1", b1);
  // physics.md: SW-B3 has 0.75 of SW-A1's peak and 0.5625 of its energy (A1, A4 within 1 %).
  const double e1 = sw::acoustic_energy(preset("SW-A1"), d_S3).E_p;
  EXPECT_NEAR(sw::features(preset("SW-B3")).p_peak, 0.75 * 20e6, 1.0);
  EXPECT_NEAR(sw::acoustic_energy(preset("SW-B3"), d_S3).E_p, 0.5625 * e1, 0.01 * 0.5625 * e1);
  EXPECT_EQ(sw::preset_names().size(), 14u);
}

TEST(MakeWaveform, RejectsBadSpecs) {
  const auto bad = [](auto edit) {
    sw::WaveformSpec spec;
    edit(spec);
    EXPECT_THROW(sw::make_waveform(spec), shockfrac::InputError);
  };
  bad([](sw::WaveformSpec& s) { s.duration = -1e-6; });
  bad([](sw::WaveformSpec& s) { s.beta = 0.9; });
  bad([](sw::WaveformSpec& s) { s.t1 = 0.0; });
  bad([](sw::WaveformSpec& s) { s.p_max = 0.0; });
  bad([](sw::WaveformSpec& s) { s.scale = -2.0; });
  bad([](sw::WaveformSpec& s) { s.preset = "SW-C9"; });
  bad([](sw::WaveformSpec& s) { s.preset = "SW-A1", s.trace = "x.csv"; });
  // A trace the case validated but that is gone when the waveform is built: an I/O error.
  sw::WaveformSpec vanished;
  vanished.trace = "/nonexistent/trace.csv";
  EXPECT_THROW(sw::make_waveform(vanished), shockfrac::IOError);
  try {
    sw::WaveformSpec spec;
    spec.beta = 0.5;
    sw::make_waveform(spec);
    FAIL();
  } catch (const shockfrac::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beta"), std::string::npos);
  }
}

TEST(MakeWaveform, DefaultWaveformIsNoWave) {
  const sw::Waveform none;
  EXPECT_EQ(none.duration(), 0.0);
  EXPECT_EQ(none.pressure(0.0), 0.0);
  EXPECT_EQ(none.pressure(1e-6), 0.0);
}

TEST(MakeWaveform, SpecScaleAppliesOnceAndComposesWithPresets) {
  sw::WaveformSpec spec;
  spec.scale = 2.0;
  EXPECT_NEAR(sw::features(sw::make_waveform(spec)).p_peak, 2.0 * 52e6, 1.0);
  spec.preset = "SW-B1"; // 1.5 x SW-A4
  EXPECT_NEAR(sw::features(sw::make_waveform(spec)).p_peak, 3.0 * 20e6, 1.0);
}
