// Plane P wave in a wide disc (verification.md 4): sigma_xx near the axis equals
// -p(t - x/C_L) before the edge and distal waves arrive, axisymmetric and 3D slice.
#include "solid/mesh_generation.hpp"
#include "solid_verification.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

struct Probe {
  std::vector<std::uint32_t> elements; // near the axis point, weighted by volume
};

/// Max over t of |mean over probe elements of (sigma_xx + p(t - x_e / C_L))| / P.
double plane_wave_error(SolidModel& model, double x_probe, double radius, double P, double T,
                        double t_end) {
  const double C = model.material().C_L();
  std::vector<std::uint32_t> near;
  for (std::size_t e = 0; e < model.elements(); ++e) {
    const auto c = model.centroid(e);
    if (std::hypot(c[0] - x_probe, std::hypot(c[1], c[2])) < radius)
      near.push_back(static_cast<std::uint32_t>(e));
  }
  if (near.empty()) {
    ADD_FAILURE() << "no element near the probe";
    return 1.0;
  }
  double err = 0.0, peak = 0.0;
  verify::run_pressure(
      model, "proximal", [&](double t) { return verify::sin2_pulse(t, P, T); }, t_end,
      [&](const SolidModel& m) {
        double sum = 0.0, vol = 0.0, ref = 0.0;
        for (auto e : near) {
          const double w = m.element_volume(e);
          sum += w * (m.stress(e)[0] + verify::sin2_pulse(m.time() - m.centroid(e)[0] / C, P, T));
          ref += w * m.stress(e)[0];
          vol += w;
        }
        err = std::max(err, std::abs(sum / vol) / P);
        peak = std::max(peak, -ref / vol);
      });
  EXPECT_GT(peak, 0.9 * P); // the pulse did arrive
  return err;
}

} // namespace

TEST(SolidPlaneWave, AxisymmetricDisc) {
  // L = 3.5 mm, R = 4.5 mm; probe at x = 1.5 mm: the edge wave arrives at
  // (sqrt(x^2 + R^2) - x) / C_L = 0.78 us after the front, the distal reflection 0.97 us after.
  const double L = 3.5e-3, R = 4.5e-3, h = 0.05e-3, P = 10e6, T = 0.6e-6, x = 1.5e-3;
  SolidOptions o;
  o.damage.model = DamageModel::none;
  SolidModel model(axisymmetric_rectangle(L, R, static_cast<int>(L / h), static_cast<int>(R / h)),
                   o);
  const double t_end = x / model.material().C_L() + T + 0.1e-6;
  const double err = plane_wave_error(model, x, 1.0 * h, P, T, t_end);
  std::printf("[ solid ] plane wave, axisymmetric h = %.3g mm: max |error| = %.3f %% of peak\n",
              h * 1e3, 100 * err);
  EXPECT_LT(err, 0.03);
}

TEST(SolidPlaneWave, ThreeDimensionalSlice) {
  const double L = 3.5e-3, R = 4.5e-3, h = 0.15e-3, P = 10e6, T = 0.6e-6, x = 1.5e-3;
  SolidOptions o;
  o.damage.model = DamageModel::none;
  o.body.length = L, o.body.diameter = 2 * R, o.h = h;
  SolidModel model(o, Geometry::three_d);
  const double t_end = x / model.material().C_L() + T + 0.1e-6;
  const double err = plane_wave_error(model, x, 1.5 * h, P, T, t_end);
  std::printf("[ solid ] plane wave, 3D slice h = %.3g mm (%zu tets): max |error| = %.3f %% of "
              "peak\n",
              h * 1e3, model.elements(), 100 * err);
  EXPECT_LT(err, 0.03);
}

TEST(SolidPlaneWave, AxisymmetricDiscWithBulkViscosity) {
  const double L = 3.5e-3, R = 4.5e-3, h = 0.05e-3, P = 10e6, T = 0.6e-6, x = 1.5e-3;
  SolidOptions o;
  o.damage.model = DamageModel::none;
  o.bulk_viscosity = {0.06, 1.5};
  SolidModel model(axisymmetric_rectangle(L, R, static_cast<int>(L / h), static_cast<int>(R / h)),
                   o);
  const double t_end = x / model.material().C_L() + T + 0.1e-6;
  const double err = plane_wave_error(model, x, 1.0 * h, P, T, t_end);
  std::printf("[ solid ] plane wave, axisymmetric h = %.3g mm, bulk viscosity (0.06, 1.5): max "
              "|error| = %.3f %% of peak\n",
              h * 1e3, 100 * err);
  EXPECT_LT(err, 0.03);
}
