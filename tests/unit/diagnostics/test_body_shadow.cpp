// Issue 18: E_p over the body's own shadow. A sphere of radius R shades a disc of radius R: the
// weighted area is pi R^2 (no profile) or the disc's integral of g^2 (lithotripter focus), for the
// axisymmetric section (exact up to the polygon) and the 3D slice (rasterised).
#include "diagnostics/body_shadow.hpp"
#include "diagnostics/energy_budget.hpp"
#include "solid/gmsh_io.hpp"
#include "solid/mesh_generation.hpp"
#include "support/sphere_geo.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <numbers>

using namespace shockfrac;
using waveform::RadialProfile;

namespace {
constexpr double R = 2.5e-3;
}

TEST(BodyShadow, AxisymmetricSphereShadesItsDisc) {
  const auto dir = test::scratch_dir("shadow_axi");
  std::filesystem::create_directories(dir);
  test::write_axisymmetric_sphere_geo(dir / "sphere.geo", R, true);
  const auto m = solid::read_msh(dir / "sphere.geo", Geometry::axisymmetric, 0.25e-3);
  const double disc = std::numbers::pi * R * R;
  EXPECT_NEAR(diagnostics::shadow_weighted_area(m, RadialProfile::none), disc, 1e-9 * disc);
  const double focal = waveform::weighted_area(2 * R, RadialProfile::lithotripter_focal);
  EXPECT_NEAR(diagnostics::shadow_weighted_area(m, RadialProfile::lithotripter_focal), focal,
              1e-9 * focal);
  // E_p scales with the shadow: the 5 mm sphere gets (2.5 / 4.715)^2 of the S3 cylinder's.
  const waveform::Waveform w = waveform::make_waveform(waveform::WaveformSpec{});
  const waveform::Water water;
  const auto sphere = diagnostics::energy_budget_over(w, disc, water, 8e6, 0, 0);
  const auto cylinder =
      diagnostics::energy_budget(w, 9.43e-3, RadialProfile::none, water, 8e6, 0, 0);
  EXPECT_NEAR(sphere.E_p / cylinder.E_p, std::pow(R / 4.715e-3, 2), 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(BodyShadow, SphereSliceShadesItsDisc) {
  const auto dir = test::scratch_dir("shadow_3d");
  std::filesystem::create_directories(dir);
  test::write_sphere_slice_geo(dir / "sphere.geo", R);
  const auto m = solid::read_msh(dir / "sphere.geo", Geometry::three_d, 0.5e-3);
  const double disc = std::numbers::pi * R * R;
  EXPECT_NEAR(diagnostics::shadow_weighted_area(m, RadialProfile::none), disc, 0.02 * disc);
  const double focal = waveform::weighted_area(2 * R, RadialProfile::lithotripter_focal);
  EXPECT_NEAR(diagnostics::shadow_weighted_area(m, RadialProfile::lithotripter_focal), focal,
              0.02 * focal);
  std::filesystem::remove_all(dir);
}

TEST(BodyShadow, CylinderSectionMatchesTheClosedForm) {
  const auto m = solid::cylinder_mesh(Geometry::axisymmetric, 10.34e-3, 9.43e-3, 0.3e-3);
  const double closed = waveform::weighted_area(9.43e-3, RadialProfile::lithotripter_focal);
  EXPECT_NEAR(diagnostics::shadow_weighted_area(m, RadialProfile::lithotripter_focal), closed,
              1e-9 * closed);
}
