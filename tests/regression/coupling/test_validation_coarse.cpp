// A coarse validation run (cases/validation-coarse.yaml at solid and fluid h = 0.2 mm, 6 us:
// before the first erosion) through the driver, asserting physics (P-wave transit, where damage
// grows) and a complete, self-consistent summary (design.md 5, physics.md 2.5, 5).
#include "io/case.hpp"
#include "run/driver.hpp"
#include "support/csv_columns.hpp"
#include "support/temp_dir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace shockfrac;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double L = 10.34e-3, d = 9.43e-3, t_end = 6e-6;

using test::read_csv;

/// The DataArrays of a VTK XML file as written by io/vtk (appended raw binary, UInt64 block
/// headers), converted to double.
std::map<std::string, std::vector<double>> read_vtk_appended(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string tag = "<AppendedData encoding=\"raw\">";
  const std::size_t start = data.find('_', data.find(tag) + tag.size()) + 1;
  const std::string header = data.substr(0, start);
  const std::regex array_re(
      R"re(<DataArray type="(\w+)" Name="([^"]+)" NumberOfComponents="(\d+)" format="appended" offset="(\d+)"/>)re");
  std::map<std::string, std::vector<double>> arrays;
  for (std::sregex_iterator m(header.begin(), header.end(), array_re), e; m != e; ++m) {
    const std::string type = (*m)[1];
    const std::size_t at = start + std::stoull((*m)[4]);
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, data.data() + at, sizeof bytes);
    const char* p = data.data() + at + sizeof bytes;
    std::vector<double>& out = arrays[(*m)[2]];
    auto convert = [&]<class T>(T) {
      for (std::size_t i = 0; i < bytes / sizeof(T); ++i) {
        T v;
        std::memcpy(&v, p + i * sizeof(T), sizeof(T));
        out.push_back(static_cast<double>(v));
      }
    };
    if (type == "Float64")
      convert(double{});
    else if (type == "Float32")
      convert(float{});
    else if (type == "Int64")
      convert(std::int64_t{});
    else if (type == "UInt8")
      convert(std::uint8_t{});
    else
      ADD_FAILURE() << "unknown VTK type " << type;
  }
  return arrays;
}

/// Time at which s(t) first crosses `level` going up, linearly interpolated.
double crossing(const std::vector<double>& t, const std::vector<double>& s, double level) {
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k - 1] < level && s[k] >= level)
      return t[k - 1] + (t[k] - t[k - 1]) * (level - s[k - 1]) / (s[k] - s[k - 1]);
  return std::nan("");
}

/// Arrival of the P wave at a probe point: where the axial velocity (central differences of the
/// sampled u_x) first reaches half its first peak (the peak within 0.5 us of exceeding 20 % of
/// its overall maximum). The same detector at both faces cancels the front's width.
double arrival(const std::vector<double>& t, const std::vector<double>& ux) {
  std::vector<double> tv, v;
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    tv.push_back(t[k]);
    v.push_back((ux[k + 1] - ux[k - 1]) / (t[k + 1] - t[k - 1]));
  }
  const double v_max = *std::max_element(v.begin(), v.end());
  const auto first = std::find_if(v.begin(), v.end(), [&](double x) { return x > 0.2 * v_max; });
  const double t_first = tv[first - v.begin()];
  double peak = 0;
  for (std::size_t k = first - v.begin(); k < v.size() && tv[k] <= t_first + 0.5e-6; ++k)
    peak = std::max(peak, v[k]);
  return crossing(tv, v, 0.5 * peak);
}

struct CoarseRun {
  fs::path dir;
  run::RunResult result;
  io::CaseOptions options;
};

const CoarseRun& coarse_run() {
  static const CoarseRun r = [] {
    CoarseRun out;
    out.dir = shockfrac::test::scratch_dir("validation_coarse");
    fs::remove_all(out.dir);
    const std::vector<std::string> overrides{
        "solid.h=0.2 mm",
        "fluid.grid.h=0.2 mm",
        fmt::format("time.end={} us", t_end * 1e6),
        "output.every=1 us",
        "output.at=[]",
        "output.dir=" + out.dir.string(),
        "output.probes=[{name: L3, from: [0 mm, 0 mm], to: [10.34 mm, 0 mm], n: 53, "
        "fields: [sigma1, D, ux], every: 0.01 us}]"};
    out.options =
        io::load_case(fs::path(SHOCKFRAC_SOURCE_DIR) / "cases/validation-coarse.yaml", overrides);
    run::RunControl control;
    control.progress = core::Progress::Mode::quiet;
    control.echo_log = false;
    out.result = run::run_case(out.options, control);
    return out;
  }();
  return r;
}

/// The L3 columns of the probe point nearest to x.
std::map<std::string, std::vector<double>> probe_at(double x) {
  const auto all = read_csv(coarse_run().dir / "probes/L3.csv");
  double best = 1e30;
  for (double xi : all.at("x")) best = std::abs(xi - x) < std::abs(best - x) ? xi : best;
  std::map<std::string, std::vector<double>> out;
  for (std::size_t k = 0; k < all.at("x").size(); ++k)
    if (all.at("x")[k] == best)
      for (const auto& [name, column] : all) out[name].push_back(column[k]);
  return out;
}

double wave_speed_CL(const io::CaseOptions& o) {
  const auto& m = o.solid->material;
  return std::sqrt(m.E * (1 - m.nu) / ((1 + m.nu) * (1 - 2 * m.nu)) / m.rho);
}

} // namespace

TEST(ValidationCoarse, RunsToTheEnd) {
  const CoarseRun& r = coarse_run();
  ASSERT_TRUE(r.result.completed) << r.result.message;
  EXPECT_EQ(r.result.summary["status"], "completed");
  std::printf("[ coupled ] validation-coarse at h = 0.2 mm to %.0f us: %.2f s wall\n", t_end * 1e6,
              r.result.summary["performance"]["wall_s"].get<double>());
}

// The transmitted P wave crosses the body on the axis in L / C_L (2.496 us). The front reaches the
// proximal face earlier than the linear -front / c0 = 2.07 us: the 52 MPa pulse outruns c0 over its
// 3 mm approach (shock speed and c + u > c0), so the proximal arrival is measured, not assumed.
TEST(ValidationCoarse, PWaveCrossesTheBodyAtCL) {
  ASSERT_TRUE(coarse_run().result.completed);
  const auto proximal = probe_at(0.0), distal = probe_at(L);
  const double t_p = arrival(proximal.at("t"), proximal.at("ux"));
  const double t_d = arrival(distal.at("t"), distal.at("ux"));
  const double transit = L / wave_speed_CL(coarse_run().options);
  std::printf("[ coupled ] P wave on the axis: proximal %.4f us, distal %.4f us, transit %.4f us "
              "against L / C_L = %.4f us (%+.2f %%)\n",
              t_p * 1e6, t_d * 1e6, (t_d - t_p) * 1e6, transit * 1e6,
              100 * ((t_d - t_p) / transit - 1));
  EXPECT_NEAR(t_d - t_p, transit, 0.02 * transit);
  EXPECT_GT(t_p, 1.7e-6);
  EXPECT_LT(t_p, 2.1e-6);
}

// Damage needs sigma_1 > sigma_star = 16.3 MPa: none while only the compressive phase has crossed
// the body (up to the distal arrival), then it grows on the axis where the distal reflection meets
// the incident tensile tail, in the interior; the distal face stays nearly intact and the
// proximal face (loaded by the incident tensile tail and the lateral releases) well below the
// interior peak (at the validation resolution, 6 us: 0.19 against 0.52 with MP5).
TEST(ValidationCoarse, DamageGrowsWhereTensileWavesSuperpose) {
  ASSERT_TRUE(coarse_run().result.completed);
  const auto history = read_csv(coarse_run().dir / "history.csv");
  const double t_distal = 2.07e-6 + L / wave_speed_CL(coarse_run().options);
  double D_early = 0;
  for (std::size_t k = 0; k < history.at("t").size(); ++k)
    if (history.at("t")[k] <= t_distal) D_early = std::max(D_early, history.at("D_avg")[k]);
  EXPECT_EQ(D_early, 0.0) << "damage before any tension could exceed sigma_star";

  const auto all = read_csv(coarse_run().dir / "probes/L3.csv");
  double D_peak = 0, x_peak = 0, D_proximal = 0, D_distal = 0;
  for (std::size_t k = 0; k < all.at("t").size(); ++k) {
    if (std::abs(all.at("t")[k] - t_end) > 1e-12) continue;
    const double x = all.at("x")[k], D = all.at("D")[k];
    if (D > D_peak) D_peak = D, x_peak = x;
    if (x < 0.1 * L) D_proximal = std::max(D_proximal, D);
    if (x > 0.9 * L) D_distal = std::max(D_distal, D);
  }
  const double D_max = coarse_run().result.summary["damage"]["D_max"].get<double>();
  std::printf("[ coupled ] damage on the axis at %.0f us: peak %.3f at x = %.2f mm (%.2f L), "
              "proximal tenth %.4f, distal tenth %.4f; D_max %.3f\n",
              t_end * 1e6, D_peak, x_peak * 1e3, x_peak / L, D_proximal, D_distal, D_max);
  EXPECT_GT(D_peak, 0.05);
  EXPECT_GT(x_peak, 0.25 * L);
  EXPECT_LT(x_peak, 0.75 * L);
  EXPECT_LT(D_proximal, 0.5 * D_peak);
  EXPECT_LT(D_distal, 0.1 * D_peak);
  EXPECT_GE(D_max, D_peak * (1 - 1e-6));
  EXPECT_LT(D_max, coarse_run().options.solid->damage.D_c); // no erosion yet: a clean run
}

TEST(ValidationCoarse, SummaryIsCompleteAndSelfConsistent) {
  const CoarseRun& r = coarse_run();
  ASSERT_TRUE(r.result.completed);
  std::ifstream in(r.dir / "summary.json");
  const json s = json::parse(in);
  EXPECT_EQ(s, r.result.summary);
  const std::map<std::string, std::vector<std::string>> keys{
      {"time", {"end", "steps", "dt_fluid", "dt_solid"}},
      {"fluid", {"cells", "active_cells"}},
      {"solid", {"nodes", "elements", "volume"}},
      {"damage", {"D_avg", "D_max"}},
      {"fracture",
       {"occurred", "first_time", "first_position", "location_x", "critical_zone", "eroded",
        "cracks", "largest_crack", "area"}},
      {"energy",
       {"E_p", "E_p_tensile", "E_T", "E_T_estimate", "E_fr", "efficiency", "W_in", "E_k", "E_s",
        "E_d", "E_er", "E_q", "closure", "fluid_balance"}},
      {"performance",
       {"wall_s", "threads", "ns_per_cell_stage", "ns_per_element_step", "peak_rss_mb", "share"}}};
  for (const char* k : {"case", "geometry", "shockfrac_version"}) EXPECT_TRUE(s.contains(k)) << k;
  for (const auto& [block, names] : keys)
    for (const auto& k : names)
      EXPECT_TRUE(s.contains(block) && s[block].contains(k)) << block << "." << k;
  for (const char* k : {"fluid", "solid", "intersector", "load_transfer", "output"})
    EXPECT_TRUE(s["performance"]["share"].contains(k)) << "share." << k;
  for (const char* k : {"value", "position", "time"})
    EXPECT_TRUE(s["stress"]["sigma_max"].contains(k)) << "sigma_max." << k;
  if (::testing::Test::HasFailure()) return;

  EXPECT_EQ(s["case"], "validation-coarse");
  EXPECT_EQ(s["geometry"], "axisymmetric");
  EXPECT_EQ(s["shockfrac_version"], SHOCKFRAC_VERSION);
  EXPECT_DOUBLE_EQ(s["time"]["end"].get<double>(), t_end);
  const auto history = read_csv(r.dir / "history.csv");
  EXPECT_EQ(history.at("t").size(), s["time"]["steps"].get<std::size_t>() + 1);
  EXPECT_GT(s["time"]["dt_fluid"].get<double>(), 0);
  EXPECT_GT(s["time"]["dt_solid"].get<double>(), 0);
  EXPECT_GT(s["fluid"]["active_cells"].get<double>(), 0);
  EXPECT_LT(s["fluid"]["active_cells"].get<double>(), s["fluid"]["cells"].get<double>());

  // The body: exact revolved volume (a meshed rectangle in (x, r)).
  const double volume = std::numbers::pi * d * d * L / 4;
  EXPECT_NEAR(s["solid"]["volume"].get<double>(), volume, 1e-6 * volume);

  // D_avg against the volume average of D in the last snapshot (t = end), element volumes
  // 2 pi r_centroid A from the written mesh.
  const auto vtu = read_vtk_appended(
      r.dir / fmt::format("fields/solid_{:04d}.vtu", static_cast<int>(t_end / 1e-6)));
  const auto& pts = vtu.at("Points");
  const auto& conn = vtu.at("connectivity");
  const auto& D = vtu.at("D");
  ASSERT_EQ(D.size(), s["solid"]["elements"].get<std::size_t>());
  ASSERT_EQ(pts.size(), 3 * s["solid"]["nodes"].get<std::size_t>());
  ASSERT_EQ(conn.size(), 3 * D.size()); // triangles
  double dv = 0, v = 0, D_max = 0;
  for (std::size_t e = 0; e < D.size(); ++e) {
    const auto node = [&](int a, int c) {
      return pts[3 * static_cast<std::size_t>(conn[3 * e + a]) + c];
    };
    const double area = 0.5 * std::abs((node(1, 0) - node(0, 0)) * (node(2, 1) - node(0, 1)) -
                                       (node(2, 0) - node(0, 0)) * (node(1, 1) - node(0, 1)));
    const double w = 2 * std::numbers::pi * (node(0, 1) + node(1, 1) + node(2, 1)) / 3 * area;
    dv += w * D[e], v += w, D_max = std::max(D_max, D[e]);
  }
  EXPECT_NEAR(v, volume, 1e-9 * volume);
  const double D_avg = s["damage"]["D_avg"].get<double>();
  std::printf("[ coupled ] D_avg %.6g (summary) against %.6g (solid_0006.vtu), D_max %.6g / %.6g; "
              "volume %.6g m3 (pi d^2 L / 4 = %.6g)\n",
              D_avg, dv / v, s["damage"]["D_max"].get<double>(), D_max,
              s["solid"]["volume"].get<double>(), volume);
  EXPECT_GT(D_avg, 0);
  EXPECT_NEAR(dv / v, D_avg, 1e-5 * D_avg); // D written as Float32
  EXPECT_NEAR(D_max, s["damage"]["D_max"].get<double>(), 1e-6);

  // sigma_max bounds every sampled sigma_1: the L3 probe, every field snapshot, the history.
  const double sigma_max = s["stress"]["sigma_max"]["value"].get<double>();
  const auto probe = read_csv(r.dir / "probes/L3.csv");
  const double probe_max = *std::max_element(probe.at("sigma1").begin(), probe.at("sigma1").end());
  double field_max = -1e300;
  for (int i = 0; fs::exists(r.dir / fmt::format("fields/solid_{:04d}.vtu", i)); ++i) {
    const auto f = read_vtk_appended(r.dir / fmt::format("fields/solid_{:04d}.vtu", i));
    field_max =
        std::max(field_max, *std::max_element(f.at("sigma1").begin(), f.at("sigma1").end()));
  }
  const double history_max =
      *std::max_element(history.at("sigma1_max").begin(), history.at("sigma1_max").end());
  std::printf("[ coupled ] sigma_max %.4g MPa at t = %.3f us; probe L3 max %.4g, fields max %.4g, "
              "history max %.4g MPa\n",
              sigma_max * 1e-6, s["stress"]["sigma_max"]["time"].get<double>() * 1e6,
              probe_max * 1e-6, field_max * 1e-6, history_max * 1e-6);
  EXPECT_GE(sigma_max, probe_max * (1 - 1e-9)); // CSVs: 10 significant digits, rounded
  EXPECT_GE(sigma_max, field_max * (1 - 1e-6)); // Float32 fields
  EXPECT_GE(sigma_max, history_max * (1 - 1e-9));
  EXPECT_LT(sigma_max, 1.05 * history_max);
  EXPECT_GT(sigma_max, r.options.solid->damage.sigma_star); // it did damage
  const auto pos = s["stress"]["sigma_max"]["position"];
  EXPECT_GE(pos[0].get<double>(), 0);
  EXPECT_LE(pos[0].get<double>(), L);
  EXPECT_GE(pos[1].get<double>(), 0);
  EXPECT_LE(pos[1].get<double>(), d / 2);
  EXPECT_GT(s["stress"]["sigma_max"]["time"].get<double>(), 0);
  EXPECT_LE(s["stress"]["sigma_max"]["time"].get<double>(), t_end);

  // No fracture yet; energies of the em-lithotripter pulse (physics.md 2.5, verification.md 3).
  EXPECT_FALSE(s["fracture"]["occurred"].get<bool>());
  EXPECT_TRUE(s["fracture"]["first_time"].is_null());
  EXPECT_EQ(s["fracture"]["eroded"].get<int>(), 0);
  EXPECT_EQ(s["fracture"]["area"].get<double>(), 0.0);
  const double E_p = s["energy"]["E_p"].get<double>();
  EXPECT_NEAR(E_p, 40.25e-3, 0.01 * 40.25e-3);
  const double Z1 = 1000 * 1449.06, Z2 = 1995 * wave_speed_CL(r.options);
  EXPECT_NEAR(s["energy"]["E_T_estimate"].get<double>(),
              E_p * 4 * Z1 * Z2 / ((Z1 + Z2) * (Z1 + Z2)), 1e-3 * E_p);
  EXPECT_EQ(s["energy"]["E_T"].get<double>(), s["energy"]["W_in"].get<double>()); // physics.md 6.2
  EXPECT_GT(s["energy"]["E_T"].get<double>(), 0);
  EXPECT_GT(s["energy"]["E_p_tensile"].get<double>(), 0);
  EXPECT_LT(s["energy"]["E_p_tensile"].get<double>(), E_p);
  EXPECT_EQ(s["energy"]["E_fr"].get<double>(), 0.0);
  EXPECT_EQ(s["energy"]["efficiency"].get<double>(), 0.0);

  // Performance: positive counters, shares of the wall time.
  const auto& perf = s["performance"];
  EXPECT_GT(perf["wall_s"].get<double>(), 0);
  EXPECT_GE(perf["threads"].get<int>(), 1);
  EXPECT_GT(perf["ns_per_cell_stage"].get<double>(), 0);
  EXPECT_GT(perf["ns_per_element_step"].get<double>(), 0);
  EXPECT_GT(perf["peak_rss_mb"].get<double>(), 0);
  double share = 0;
  for (const auto& [k, value] : perf["share"].items()) {
    EXPECT_GE(value.get<double>(), 0) << k;
    share += value.get<double>();
  }
  EXPECT_LE(share, 1.0 + 1e-9);
}
