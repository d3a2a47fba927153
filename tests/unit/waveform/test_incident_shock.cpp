// The incident-shock initial state (physics.md 2.2) against verification.md section 3.
#include "waveform/incident_shock.hpp"
#include "waveform/presets.hpp"
#include "waveform/radial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace sw = shockfrac::waveform;

namespace {

// A flat 20 MPa pulse of 10 us (a two-sample linear trace).
sw::IncidentShock flat_20MPa() {
  sw::IncidentShock s{sw::Waveform::trace({{0.0, 10e-6}, {20e6, 20e6}}, sw::Interpolation::linear)};
  return s;
}

} // namespace

TEST(IncidentShock, AmbientSoundSpeed) {
  EXPECT_NEAR(sw::ambient_sound_speed(flat_20MPa()), 1449.059, 1e-3);
}

TEST(IncidentShock, SimpleWaveVelocityAt20MPa) {
  const auto s = flat_20MPa();
  const auto st = sw::incident_state(s, -10e-3, 0.0);
  EXPECT_NEAR(st.p, 20e6 + 1e5, 1e-6);
  EXPECT_NEAR(st.u, 13.574, 1e-3); // verification.md 3
  // density on the isentrope through the ambient state: p + p_inf ~ rho^gamma
  const double ratio = (st.p + s.water.eos.p_inf) / (s.water.p0 + s.water.eos.p_inf);
  EXPECT_NEAR(std::log(st.rho / s.water.rho0) * s.water.eos.gamma, std::log(ratio), 1e-12);
  // left-running Riemann invariant u - 2c/(gamma-1) equals the ambient one
  const double c = std::sqrt(s.water.eos.gamma * (st.p + s.water.eos.p_inf) / st.rho);
  const double c0 = sw::ambient_sound_speed(s);
  EXPECT_NEAR(st.u - 2 * c / (s.water.eos.gamma - 1), -2 * c0 / (s.water.eos.gamma - 1), 1e-9);
}

TEST(IncidentShock, LinearEq7VelocityAt20MPa) {
  auto s = flat_20MPa();
  s.velocity = sw::IncidentVelocity::linear;
  const auto st = sw::incident_state(s, -5e-3, 0.0);
  EXPECT_NEAR(st.u, 13.802, 1e-3); // verification.md 3
  EXPECT_NEAR(st.u, 20e6 / (1000.0 * 1449.059), 1e-5);
}

TEST(IncidentShock, PulseOccupiesExactlyTheInterval) {
  const auto s = flat_20MPa();
  const double tail = s.front - 1449.059 * 10e-6;
  EXPECT_NEAR(sw::pulse_tail(s), tail, 1e-8);
  const double eps = 1e-9;
  EXPECT_GT(sw::incident_state(s, s.front - eps, 0.0).p, 1e7);
  EXPECT_GT(sw::incident_state(s, sw::pulse_tail(s) + eps, 0.0).p, 1e7);
  for (double x : {s.front + eps, sw::pulse_tail(s) - eps, 0.0, -1.0}) {
    const auto st = sw::incident_state(s, x, 0.0);
    EXPECT_EQ(st.p, 1e5);
    EXPECT_EQ(st.rho, 1000.0);
    EXPECT_EQ(st.u, 0.0);
  }
}

TEST(IncidentShock, SpatialMapOfTheWaveform) {
  sw::WaveformSpec spec;
  spec.preset = "SW-A4";
  sw::IncidentShock s{sw::make_waveform(spec)};
  const double c0 = sw::ambient_sound_speed(s);
  for (double t : {50e-9, 1e-6, 3e-6, 9e-6}) {
    const auto st = sw::incident_state(s, s.front - c0 * t, 0.0);
    EXPECT_NEAR(st.p, 1e5 + s.waveform.pressure(t), 1e-6);
  }
  s.radial = sw::RadialProfile::lithotripter_focal;
  const double x = s.front - c0 * 1e-6;
  const auto on_axis = sw::incident_state(s, x, 0.0), off = sw::incident_state(s, x, 4e-3);
  EXPECT_NEAR(off.p - 1e5, sw::radial_amplitude(s.radial, 4e-3) * (on_axis.p - 1e5), 1e-6);
}

TEST(RadialProfile, LithotripterFocalValues) {
  const auto g = [](double r) {
    return sw::radial_amplitude(sw::RadialProfile::lithotripter_focal, r);
  };
  EXPECT_DOUBLE_EQ(g(0.0), 1.0);
  EXPECT_NEAR(g(12e-3), 0.138, 5e-4);
  // the quartic evaluated by hand at 5 mm
  EXPECT_NEAR(g(5e-3), -5e-5 * 625 + 1.04e-3 * 125 + 1.65e-3 * 25 - 0.155 * 5 + 1.0, 1e-12);
  EXPECT_EQ(g(15.3e-3), g(12e-3));
  EXPECT_EQ(g(40e-3), g(12e-3));
  for (int i = 1; i <= 1000; ++i) {
    EXPECT_GE(g(i * 5e-5), 0.0);
    EXPECT_LE(g(i * 1.2e-5), g((i - 1) * 1.2e-5)); // decreasing to the hold radius
  }
  EXPECT_EQ(sw::radial_amplitude(sw::RadialProfile::none, 7e-3), 1.0);
}

// The free field at time t: the initial state carried along its characteristic, x = x0 +
// (u + c)(x0) t, for a smooth pulse (beta = 2, no tension, t1_bar = 0.15) before they cross.
TEST(IncidentShock, FreeFieldCarriedAlongCharacteristics) {
  sw::IncidentShock s{sw::Waveform::model({1.0, 2.0, 0.15}, 2e-6, 20e6)};
  s.front = -0.3e-3;
  const double t = 2e-6, c0 = sw::ambient_sound_speed(s);
  double p_max = 0.0;
  for (double x = s.front - 3.2e-3; x < s.front + c0 * t + 0.2e-3; x += 0.01e-3) {
    const auto st = sw::incident_state(s, x, 0.0, t);
    const double speed = st.u + std::sqrt(s.water.eos.gamma * (st.p + s.water.eos.p_inf) / st.rho);
    const auto origin = sw::incident_state(s, x - speed * t, 0.0);
    EXPECT_NEAR(st.p, origin.p, 1e-6 * 20e6) << "x = " << x;
    EXPECT_NEAR(st.u, origin.u, 1e-6) << "x = " << x;
    p_max = std::max(p_max, st.p);
  }
  EXPECT_NEAR(p_max, 20e6 + 1e5, 0.01 * 20e6); // a simple wave keeps its values
  EXPECT_EQ(sw::incident_state(s, s.front + c0 * t + 1e-9, 0.0, t).p, 1e5);
  EXPECT_EQ(sw::incident_state(s, -1e-3, 0.0, 0.0).p, sw::incident_state(s, -1e-3, 0.0).p);
}
