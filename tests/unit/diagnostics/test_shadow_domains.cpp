// Issue 18: E_p over a sphere's shadow in the half (symmetry [z]) and full ([]) domains, centred
// and 2 mm off the axis in y, against closed forms computed here, independently of the code's
// quadrature: the integral of g(r)^2 over the disc of the sphere's radius (physics.md 2.2, Eq. 20).
#include "diagnostics/body_shadow.hpp"
#include "diagnostics/energy_budget.hpp"
#include "solid/solid_model.hpp"
#include "support/sphere_geo.hpp"
#include "support/temp_dir.hpp"

#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace shockfrac;
using waveform::RadialProfile;

namespace {

constexpr double R = 2.5e-3, h = 0.4e-3, pi = std::numbers::pi;
constexpr SymmetryPlanes slice{true, true}, half{false, true}, whole{false, false};

/// physics.md 2.2's focal decay, r in mm (below the 12 mm hold radius here).
double g(double mm) {
  return (((-5.0e-5 * mm + 1.04e-3) * mm + 1.65e-3) * mm - 1.55e-1) * mm + 1.0;
}

/// integral of g^2 dA (mm^2) over the disc of radius a (mm) centred c (mm) off the axis, in
/// rings about the axis: each ring r has the arc 2 acos((r^2 + c^2 - a^2) / (2 r c)) in the
/// disc for |a - c| < r < a + c; the whole ring inside a - c. The map r(phi) = r0 + (r1 - r0)
/// (1 - cos phi) / 2 takes out the arc's square-root ends (midpoint rule in phi).
double disc_integral(double a, double c) {
  auto ring = [](double r) { return 2.0 * pi * r * g(r) * g(r); };
  const int n = 20000;
  double inner = 0.0, partial = 0.0;
  const double r_in = std::max(a - c, 0.0), r_out = a + c;
  for (int i = 0; i < n; ++i) inner += ring((i + 0.5) * r_in / n) * r_in / n;
  if (c > 0.0)
    for (int i = 0; i < n; ++i) {
      const double phi = (i + 0.5) * pi / n;
      const double r = r_in + 0.5 * (r_out - r_in) * (1.0 - std::cos(phi));
      const double dr = 0.5 * (r_out - r_in) * std::sin(phi) * pi / n;
      const double arc =
          2.0 * std::acos(std::clamp((r * r + c * c - a * a) / (2 * r * c), -1.0, 1.0));
      partial += arc * r * g(r) * g(r) * dr;
    }
  return inner + partial;
}

solid::Mesh sphere(SymmetryPlanes planes, Vec3 offset = {}) {
  const auto dir = test::scratch_dir("shadow_domains");
  std::filesystem::create_directories(dir);
  const auto geo = dir / "sphere.geo";
  if (planes.y)
    test::write_sphere_slice_geo(geo, R);
  else if (planes.z)
    test::write_half_sphere_geo(geo, R);
  else
    test::write_whole_sphere_geo(geo, R);
  solid::SolidOptions o;
  o.body.shape = solid::BodyShape::gmsh;
  o.body.file = geo.string();
  o.body.symmetry = planes;
  o.body.offset = offset;
  o.h = h;
  o.damage.regularization.type = solid::Regularization::local;
  solid::Mesh m = solid::SolidModel(o, Geometry::three_d).mesh();
  std::filesystem::remove_all(dir);
  return m;
}

// The polygonal rim lies inside the circle: measured -0.34 % to -0.47 % (spheres, h = 0.4 mm
// across R = 2.5 mm) and -0.62 % (the tilted cylinder of radius 1.5 mm). A disc placed 2 mm off
// the axis weighs 10 % less, an unturned cylinder 20 % less.
constexpr double tolerance = 0.01;

} // namespace

TEST(ShadowDomains, TheClosedFormQuadratureIsExactOnKnownDiscs) {
  // g = 1 would give pi a^2; the centred ring sum is the polynomial's integral.
  double poly = 0.0; // integral of 2 pi r g^2 over [0, 2.5] term by term
  const std::array<double, 5> k{1.0, -1.55e-1, 1.65e-3, 1.04e-3, -5.0e-5};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      poly += 2 * pi * k[i] * k[j] * std::pow(2.5, i + j + 2) / (i + j + 2);
  EXPECT_NEAR(disc_integral(2.5, 0.0), poly, 1e-7 * poly);
  // A small disc far out is its area times g^2 at its centre.
  const double small = disc_integral(0.01, 3.0);
  EXPECT_NEAR(small, pi * 1e-4 * g(3.0) * g(3.0), 1e-4 * small);
}

TEST(ShadowDomains, ACentredSphereShadesItsDiscInTheSliceHalfAndFullDomains) {
  const double disc = disc_integral(R * 1e3, 0.0) * 1e-6;
  const double s =
      diagnostics::shadow_weighted_area(sphere(slice), RadialProfile::lithotripter_focal);
  const double a =
      diagnostics::shadow_weighted_area(sphere(half), RadialProfile::lithotripter_focal);
  const double w =
      diagnostics::shadow_weighted_area(sphere(whole), RadialProfile::lithotripter_focal);
  EXPECT_NEAR(s, disc, tolerance * disc);
  EXPECT_NEAR(a, disc, tolerance * disc);
  EXPECT_NEAR(w, disc, tolerance * disc);
  EXPECT_NEAR(a, s, tolerance * s) << "the half domain against the slice";
  EXPECT_NEAR(w, s, tolerance * s) << "the full domain against the slice";
  // E_p and its tensile phase scale from the S3 cylinder's (physics.md 2.5: 40.25 mJ over the
  // 9.43 mm disc) by the ratio of the weighted discs.
  waveform::WaveformSpec spec;
  spec.preset = "em-lithotripter";
  const waveform::Waveform pulse = waveform::make_waveform(spec);
  const waveform::Water water;
  const auto cylinder = diagnostics::energy_budget(
      pulse, 9.43e-3, RadialProfile::lithotripter_focal, water, 8e6, 0, 0);
  ASSERT_NEAR(cylinder.E_p, 40.25e-3, 0.005e-3);
  const double ratio = disc / (disc_integral(4.715, 0.0) * 1e-6);
  for (const double area : {a, w}) {
    const auto b = diagnostics::energy_budget_over(pulse, area, water, 8e6, 0, 0);
    EXPECT_NEAR(b.E_p, ratio * cylinder.E_p, tolerance * ratio * cylinder.E_p);
    EXPECT_NEAR(b.E_p_tensile, ratio * cylinder.E_p_tensile,
                tolerance * ratio * cylinder.E_p_tensile);
    EXPECT_NEAR(b.E_T, ratio * cylinder.E_T, tolerance * ratio * cylinder.E_T);
  }
}

TEST(ShadowDomains, AnOffAxisSphereShadesTheShiftedDisc) {
  // 2 mm off in y: the disc reaches 4.5 mm from the axis, where g has fallen to 0.37.
  const double shifted = disc_integral(R * 1e3, 2.0) * 1e-6;
  const double centred = disc_integral(R * 1e3, 0.0) * 1e-6;
  ASSERT_LT(shifted, 0.9 * centred);
  const Vec3 off{0.0, 2e-3, 0.0};
  const double a =
      diagnostics::shadow_weighted_area(sphere(half, off), RadialProfile::lithotripter_focal);
  const double w =
      diagnostics::shadow_weighted_area(sphere(whole, off), RadialProfile::lithotripter_focal);
  EXPECT_NEAR(a, shifted, tolerance * shifted);
  EXPECT_NEAR(w, shifted, tolerance * shifted);
  // Unweighted, the shadow is the disc wherever it sits.
  EXPECT_NEAR(diagnostics::shadow_weighted_area(sphere(whole, off), RadialProfile::none),
              pi * R * R, tolerance * pi * R * R);
}

TEST(ShadowDomains, ATiltedCylinderShadesItsStadium) {
  // The cylinder (length L, radius a) turned 20 degrees about z in the half domain: its axis runs
  // along (cos t, sin t, 0), its end discs project on the (y, z) plane as ellipses of semi-axes
  // a cos t (y) and a (z) centred at y = 0 and L sin t, and the shadow is their hull.
  const double L = 4e-3, a = 1.5e-3, t = 20.0 * pi / 180.0;
  solid::SolidOptions o;
  o.body.length = L, o.body.diameter = 2 * a, o.h = h;
  o.body.symmetry = half;
  o.body.rotate = {{0.0, 0.0, 1.0}, 20.0};
  o.damage.regularization.type = solid::Regularization::local;
  const solid::SolidModel model(o, Geometry::three_d);
  std::array<double, 3> box_lo{HUGE_VAL, HUGE_VAL, HUGE_VAL},
      box_hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& x : model.mesh().nodes)
    for (int i = 0; i < 3; ++i)
      box_lo[i] = std::min(box_lo[i], x[i]), box_hi[i] = std::max(box_hi[i], x[i]);
  const double chord = 0.02e-3; // the polygonal rim falls short of the circle by at most this
  const std::array<double, 3> lo{-a * std::sin(t), -a * std::cos(t), 0.0};
  const std::array<double, 3> hi{L * std::cos(t) + a * std::sin(t),
                                 L * std::sin(t) + a * std::cos(t), a};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box_lo[i], lo[i], chord) << "lower bound of coordinate " << i;
    EXPECT_NEAR(box_hi[i], hi[i], chord) << "upper bound of coordinate " << i;
  }
  EXPECT_NEAR(model.volume(), pi * a * a * L, 0.02 * pi * a * a * L);
  // g^2 over the stadium in mm: z = a sin psi (midpoint in psi), y across the hull at that z.
  const double am = a * 1e3, Lm = L * 1e3;
  double stadium = 0.0, plain = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double psi = -0.5 * pi + (i + 0.5) * pi / n;
    const double z = am * std::sin(psi), dz = am * std::cos(psi) * pi / n;
    const double half_width = am * std::cos(t) * std::cos(psi);
    const double y0 = -half_width, y1 = Lm * std::sin(t) + half_width;
    for (int j = 0; j < n; ++j) {
      const double y = y0 + (j + 0.5) * (y1 - y0) / n, dy = (y1 - y0) / n;
      const double gy = g(std::hypot(y, z));
      stadium += gy * gy * dy * dz, plain += dy * dz;
    }
  }
  EXPECT_NEAR(plain, pi * am * am * std::cos(t) + 2 * am * Lm * std::sin(t), 1e-5 * plain);
  const double shadow =
      diagnostics::shadow_weighted_area(model.mesh(), RadialProfile::lithotripter_focal);
  EXPECT_NEAR(shadow, stadium * 1e-6, tolerance * stadium * 1e-6);
  // Not the untilted disc's (which a rotation left unapplied would give).
  EXPECT_GT(shadow, 1.2 * disc_integral(am, 0.0) * 1e-6);
}
