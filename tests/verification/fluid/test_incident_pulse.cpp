// The incident pulse (physics.md 2.2; SW-A4, 20 MPa, h = 0.05 mm) travelling 10 mm through free
// water in 1D: arrival time against c0, peak, and the spurious left-running wave shed by the
// initial condition (simple-wave velocity: clean; linear Eq. 7 velocity: about 0.8 %); in
// axisymmetry, the planar pulse along the lateral far field.
#include "fluid/initial_conditions.hpp"
#include "fluid_test_util.hpp"
#include "support/incident.hpp"
#include "waveform/incident_shock.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::fluid;
using namespace shockfrac::fluid::testing;

namespace {

constexpr double p0 = 1e5, peak = 20e6, travel = 10e-3;
const double c0 = std::sqrt(6.12 * (p0 + 343e6) / 1000.0);

struct PulseResult {
  double arrival = 0;   // s: p - p0 first exceeds half the peak at x = travel
  double max_gauge = 0; // Pa: largest p - p0 seen at the probe
  double spurious = 0;  // Pa: largest |p - p0| behind the right-running pulse at the end
};

PulseResult run_pulse(waveform::IncidentVelocity velocity, double h = 0.05e-3,
                      Limiter limiter = Limiter::van_leer) {
  FluidOptions o = options(Geometry::one_d, {-26e-3}, {11e-3}, h);
  o.scheme.limiter = limiter;
  o.initial.type = InitialType::incident_shock;
  ShockOptions shock;
  shock.waveform.preset = "SW-A4";
  shock.front = 0.0;
  shock.incident_velocity = velocity;
  FluidSolver s(o, test::incident(o, shock));
  const double duration = 10e-6, t_end = travel / c0;
  PulseResult r;
  double t_prev = 0, p_prev = 0;
  while (s.time() < t_end * 1.05) {
    s.advance(s.stable_dt());
    const double p = s.sample({travel, 0, 0}).p - p0;
    r.max_gauge = std::max(r.max_gauge, p);
    if (r.arrival == 0 && p >= 0.5 * peak)
      r.arrival = t_prev + (s.time() - t_prev) * (0.5 * peak - p_prev) / (p - p_prev);
    t_prev = s.time();
    p_prev = p;
  }
  // The right-running pulse now occupies [tail + c0 t, front + c0 t]; everything left of it
  // (with 1 mm margin) is the left-running wave shed by the initial condition.
  const double tail = -c0 * duration + c0 * s.time() - 1e-3;
  const Grid& g = s.grid();
  for (int i = g.interior().lo[0]; i < g.interior().hi[0]; ++i) {
    const std::size_t c = g.index(i, 0, 0);
    if (g.centre(c)[0] < tail) r.spurious = std::max(r.spurious, std::abs(s.cell_state(c).p - p0));
  }
  return r;
}

} // namespace

TEST(IncidentPulse, SimpleWaveTravelsCleanly) {
  const PulseResult r = run_pulse(waveform::IncidentVelocity::simple_wave);
  const double t_c0 = travel / c0;
  std::printf("SW-A4 simple wave: arrival %.4f us (c0: %.4f us, %+.3f %%), peak %.3f MPa, spurious "
              "%.3f %%\n",
              r.arrival * 1e6, t_c0 * 1e6, 100 * (r.arrival - t_c0) / t_c0, r.max_gauge * 1e-6,
              100 * r.spurious / peak);
  // The 20 MPa front steepens into a weak shock (formation after about 4 mm) that runs faster
  // than c0: the half-peak arrival lies between the foot characteristic (speed c0) and the
  // peak characteristic (speed c + u of the 20 MPa state, starting t_r behind the front).
  const double g = 6.12, pinf = 343e6;
  const double rho_pk = 1000 * std::pow((p0 + peak + pinf) / (p0 + pinf), 1 / g);
  const double c_pk = std::sqrt(g * (p0 + peak + pinf) / rho_pk);
  const double u_pk = 2 * (c_pk - c0) / (g - 1);
  const double t_r = 88e-9; // SW-A4 rise time (physics.md 2.4)
  const double t_peak_char = (travel + c0 * t_r) / (c_pk + u_pk);
  EXPECT_LT(r.arrival, t_c0);
  EXPECT_GT(r.arrival, t_peak_char);
  EXPECT_NEAR(r.arrival, t_c0, 0.02 * t_c0);
  // At h = 0.05 mm the peak lives in less than a cell (the waveform falls 2 % within 25 ns =
  // 36 um behind the shock): the captured peak is about 20 % low, and converges with h below.
  EXPECT_GT(r.max_gauge, 0.75 * peak);
  EXPECT_LT(r.max_gauge, 1.02 * peak);
  EXPECT_LT(r.spurious, 0.003 * peak);
}

TEST(IncidentPulse, PeakConvergesWithResolution) {
  double previous = 1;
  for (double h : {0.05e-3, 0.025e-3, 0.0125e-3}) {
    const double err =
        std::abs(run_pulse(waveform::IncidentVelocity::simple_wave, h).max_gauge - peak) / peak;
    std::printf("SW-A4 peak error at h = %.4f mm: %.2f %%\n", h * 1e3, 100 * err);
    EXPECT_LT(err, 0.8 * previous);
    previous = err;
  }
}

// MP5 keeps the peak that MUSCL clips: at h = 0.05 mm it does what van Leer does at 0.025 mm
// (17.5 MPa against 16.1). Behind the converged shock the pressure is already 2.5 % below its
// peak 50 um (one cell) back, so no shock-capturing scheme holds 2 % at this h.
TEST(IncidentPulse, Mp5HoldsThePeakBetter) {
  const auto simple = waveform::IncidentVelocity::simple_wave;
  const PulseResult vl = run_pulse(simple), mp5 = run_pulse(simple, 0.05e-3, Limiter::mp5);
  const PulseResult fine = run_pulse(simple, 0.025e-3, Limiter::mp5);
  std::printf("SW-A4 peak at h = 0.05 mm: van Leer %.3f MPa, MP5 %.3f MPa; MP5 at 0.025 mm "
              "%.3f MPa; MP5 spurious %.3f %%\n",
              vl.max_gauge * 1e-6, mp5.max_gauge * 1e-6, fine.max_gauge * 1e-6,
              100 * mp5.spurious / peak);
  // Floors 0.3-0.5 % under the measured 0.874 peak, 1.084 van Leer and 0.927 peak (the runs are
  // deterministic; a change of the reconstruction that loses more of the peak must be looked at).
  EXPECT_GT(mp5.max_gauge, 0.87 * peak);
  EXPECT_GT(mp5.max_gauge, 1.08 * vl.max_gauge);
  EXPECT_GT(fine.max_gauge, 0.924 * peak);
  EXPECT_LT(fine.max_gauge, 1.02 * peak);
  EXPECT_LT(mp5.spurious, 0.003 * peak);
  EXPECT_NEAR(mp5.arrival, vl.arrival, 0.002 * vl.arrival);
}

TEST(IncidentPulse, LinearVelocityShedsALeftRunningWave) {
  const PulseResult r = run_pulse(waveform::IncidentVelocity::linear);
  std::printf("SW-A4 linear Eq. 7: spurious left-running wave %.3f %% of the peak\n",
              100 * r.spurious / peak);
  EXPECT_GT(r.spurious, 0.005 * peak);
  EXPECT_LT(r.spurious, 0.012 * peak);
}

// A planar pulse in an axisymmetric domain runs along the lateral far field (r = 3 mm): the far
// field takes the incoming invariant from the incident wave's free field, so the wave stays
// planar up to the boundary (x = 2 mm, to 3 us). With the ambient at rest outside, the far field
// answered it with a rarefaction of about half its pressure converging on the axis (at r = 2.3 mm,
// 2.6 us: -2.5 instead of +2.7 MPa; issue 5). Next to the boundary the steep front differs by the
// interior's own smearing of it; behind the front the axis follows the free field.
TEST(IncidentPulse, PlanarAlongTheLateralFarField) {
  FluidOptions o = options(Geometry::axisymmetric, {-4e-3, 0.0}, {8e-3, 3e-3}, 0.1e-3);
  o.initial.type = InitialType::incident_shock;
  ShockOptions shock;
  shock.waveform.alpha = 1.0;
  shock.waveform.beta = 2.0;
  shock.waveform.t1 = 0.15;
  shock.waveform.duration = 2e-6;
  shock.waveform.p_max = 20e6;
  shock.front = -0.3e-3;
  FluidSolver s(o, test::incident(o, shock));
  const waveform::IncidentShock wave = *test::incident(o, shock);
  double inner = 0, edge = 0, behind = 0, gauge = 0;
  for (int k = 1; k <= 30; ++k) {
    run_to(s, k * 0.1e-6);
    const double axis = s.sample({2e-3, 0.05e-3, 0}).p;
    const double exact = incident_field(wave, Geometry::axisymmetric, {2e-3, 0, 0}, s.time()).p;
    gauge = std::max(gauge, exact - p0);
    if (s.time() > 2.2e-6) behind = std::max(behind, std::abs(axis - exact));
    for (double r = 0.25e-3; r < 2.5e-3; r += 0.5e-3)
      inner = std::max(inner, std::abs(s.sample({2e-3, r, 0}).p - axis));
    edge = std::max(edge, std::abs(s.sample({2e-3, 2.75e-3, 0}).p - axis));
  }
  std::printf("planar pulse along the lateral far field: peak %.2f MPa; max |p(r) - p(axis)| %.3f "
              "MPa (r <= 2.25 mm), %.3f MPa (r = 2.75 mm); behind the front |p(axis) - free "
              "field| %.3f MPa\n",
              gauge * 1e-6, inner * 1e-6, edge * 1e-6, behind * 1e-6);
  EXPECT_GT(gauge, 15e6);
  EXPECT_LT(inner, 0.03 * gauge);
  EXPECT_LT(edge, 0.08 * gauge);
  EXPECT_LT(behind, 0.03 * gauge);
}
