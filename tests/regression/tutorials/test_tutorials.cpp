// Every tutorial case of cases/tutorials/ (docs/tutorials/) run coarsened to a few seconds: it
// completes and its key outputs exist with sane values.
#include "io/study_file.hpp"
#include "study/study.hpp"
#include "support/child_process.hpp"
#include "support/csv_columns.hpp"
#include "support/study_host.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

const fs::path tutorials = fs::path(SHOCKFRAC_SOURCE_DIR) / "cases" / "tutorials";

// A few seconds on one core: solid and fluid h = 0.3 mm.
const std::vector<std::string> coarse{"solid.h=0.3 mm", "fluid.grid.h=0.3 mm"};

/// `shockfrac run` of a tutorial case, coarsened, into a scratch folder; its summary.json.
nlohmann::json run_tutorial(const std::string& name, const fs::path& out) {
  fs::remove_all(out);
  std::vector<std::string> args{"run", (tutorials / (name + ".yaml")).string(), "--out",
                                out.string(), "--quiet"};
  for (const auto& s : coarse) args.insert(args.end(), {"--set", s});
  const auto r = test::run_program(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out / "summary.json");
  if (!in) return {};
  return nlohmann::json::parse(in);
}

std::size_t rows_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n > 0 ? n - 1 : 0;
}

void expect_completed_with_damage(const nlohmann::json& s) {
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["status"], "completed");
  const double D = s["damage"]["D_avg"].get<double>();
  EXPECT_TRUE(D >= 0.0 && D <= 1.0) << D;
  EXPECT_GT(s["energy"]["E_p"].get<double>(), 0.0);
  EXPECT_GT(s["energy"]["W_in"].get<double>(), 0.0);
}

} // namespace

TEST(Tutorials, ValidationCase) {
  const fs::path out = test::scratch_dir("tutorial_validation");
  const auto s = run_tutorial("validation", out);
  expect_completed_with_damage(s);
  // Eq. 20 over the S3 cross-section with the focal profile (verification.md 3): 40.25 mJ.
  EXPECT_NEAR(s["energy"]["E_p"].get<double>(), 40.25e-3, 0.01 * 40.25e-3);
  EXPECT_GT(rows_of(out / "probes" / "axis.csv"), 0u);
  EXPECT_GT(rows_of(out / "probes" / "mid_radius.csv"), 0u);
  EXPECT_TRUE(fs::exists(out / "fields" / "solid.pvd"));
}

TEST(Tutorials, StoneFromGeo) {
  const fs::path out = test::scratch_dir("tutorial_stone");
  const auto s = run_tutorial("stone", out);
  expect_completed_with_damage(s);
  EXPECT_GT(s["solid"]["elements"].get<double>(), 100.0);
  // The stone (r <= 3.4 mm) shades less than the S3 cylinder (r = 4.7 mm): about 28.6 mJ.
  EXPECT_NEAR(s["energy"]["E_p"].get<double>(), 28.6e-3, 0.05 * 28.6e-3);
  EXPECT_TRUE(fs::exists(out / "inputs" / "stone.geo"));
  EXPECT_GT(rows_of(out / "probes" / "axis.csv"), 0u);
}

TEST(Tutorials, HydrophoneTrace) {
  const fs::path out = test::scratch_dir("tutorial_hydrophone");
  const auto s = run_tutorial("hydrophone", out);
  expect_completed_with_damage(s);
  // The example trace is Eq. 22 with p_max 36.9 MPa plus noise.
  EXPECT_NEAR(s["shock"]["p_max"].get<double>(), 36.9e6, 0.03 * 36.9e6);
  EXPECT_TRUE(fs::exists(out / "inputs" / "hydrophone_example.csv"));
  EXPECT_GT(rows_of(out / "probes" / "sensor.csv"), 100u);
}

TEST(Tutorials, StudyWithPlots) {
  io::StudyOptions o = io::load_study(tutorials / "study.yaml");
  o.set.insert(o.set.end(), coarse.begin(), coarse.end());
  o.dir = test::scratch_dir("tutorial_study") / "out";
  o.jobs = 2;
  fs::remove_all(o.dir.parent_path());
  fs::create_directories(o.dir.parent_path());
  std::FILE* log = std::fopen((o.dir.parent_path() / "study.log").c_str(), "w");
  ASSERT_NE(log, nullptr);
  const auto report = study::run_study(o, test::study_host(), log);
  std::fclose(log);
  EXPECT_EQ(report.completed, 4);
  EXPECT_EQ(report.failed, 0);
  EXPECT_EQ(rows_of(o.dir / "study.csv"), 4u);
  EXPECT_TRUE(fs::exists(o.dir / "plot_1.png"));
  EXPECT_TRUE(fs::exists(o.dir / "plot_2.png"));
}

TEST(Tutorials, Calibration) {
  const fs::path out = test::scratch_dir("tutorial_calibration");
  fs::remove_all(out);
  std::vector<std::string> args{"calibrate",    (tutorials / "calibration.yaml").string(),
                                "--s",          "3,4,2",
                                "--alpha",      "2e-6,8e-6,2",
                                "--iterations", "1",
                                "--jobs",       "2",
                                "--out",        out.string()};
  for (const auto& s : coarse) args.insert(args.end(), {"--set", s});
  const auto r = test::run_program(args);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_GE(rows_of(out / "calibration.csv"), 4u);
  EXPECT_TRUE(fs::exists(out / "calibration_map.png"));
}
