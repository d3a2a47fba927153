// The two-target calibration's search (physics.md 6.7) on an analytic model of shot sequences
// (runs are a shell writing summary.json): l is scanned for a regularised case and refused for a
// local one, the objective ranks a set that fractures in the right shot at the right place
// first, a set that fractures in one shot is never the best, and calibration.csv is the map.
#include "core/error.hpp"
#include "study/calibration.hpp"
#include "study/two_target.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

std::string override_text(const std::vector<std::string>& overrides, const std::string& key) {
  for (const auto& o : overrides)
    if (o.starts_with(key + "=")) return o.substr(key.size() + 1);
  return "";
}

// Shots to fracture fall with alpha (8e-6 / alpha, rounded); the location grows with s and l.
struct Model {
  int launches = 0;
  study::StudyHost host() {
    study::StudyHost h;
    h.launch = [this](const study::RunRequest& r) {
      ++launches;
      const double s = std::stod(override_text(r.overrides, "solid.damage.s"));
      const double alpha = std::stod(override_text(r.overrides, "solid.damage.alpha"));
      const std::string l_text = override_text(r.overrides, "solid.damage.regularization.length");
      const double l = l_text.empty() ? 0.1e-3 : std::stod(l_text);
      const std::string shots = override_text(r.overrides, "shots");
      const int count = std::stoi(shots.substr(shots.find("count: ") + 7));
      const int n = std::max(1, static_cast<int>(std::lround(8e-6 / alpha)));
      const double x = 7.0e-3 + 0.4e-3 * (s - 3.0) + 2.0 * (l - 0.1e-3);
      const std::string fracture =
          n <= count ? fmt::format(R"({{"first_shot": {}, "location_x": {:.17g}}})", n, x)
                     : R"({"first_shot": null, "location_x": null})";
      const std::string summary =
          fmt::format(R"({{"status": "completed", "fracture": {}}})", fracture);
      return std::vector<std::string>{
          "/bin/sh", "-c",
          fmt::format("mkdir -p '{0}' && printf '%s' '{1}' > '{0}/summary.json'", r.folder.string(),
                      summary)};
    };
    h.plot = [](const std::string&, const std::vector<std::string>&) { return true; };
    return h;
  }
};

study::CalibrationOptions options(const fs::path& root, const std::string& damage) {
  fs::create_directories(root);
  std::ofstream(root / "case.yaml")
      << "name: two\ngeometry: axisymmetric\ntime: {end: 1 us}\nsolid: {h: 0.5 mm, damage: "
      << damage << ", load: {faces: proximal, waveform: {preset: SW-A4}}}\noutput: {every: 0 us}\n";
  study::CalibrationOptions o;
  o.base = root / "case.yaml";
  o.target = 7.6e-3;
  o.target_shots = 4;
  o.max_shots = 6;
  o.s_min = 3.0, o.s_max = 4.0, o.s_points = 3;
  o.alpha_min = 1e-6, o.alpha_max = 8e-6, o.alpha_points = 4;
  o.iterations = 4;
  o.dir = root / "out";
  o.jobs = 2;
  return o;
}

} // namespace

TEST(TwoTargetCalibration, ScansLengthWhenRegularisedAndFindsBothTargets) {
  const fs::path root = test::scratch_dir("two_target_map");
  fs::remove_all(root);
  const auto o = options(root, "{regularization: {type: nonlocal, length: 0.1 mm}}");
  Model model;
  std::FILE* log = std::fopen((root / "log.txt").c_str(), "w");
  const auto r = study::calibrate(o, model.host(), log);
  std::fclose(log);

  EXPECT_TRUE(r.length_searched);
  ASSERT_TRUE(r.best.first_shot.has_value());
  EXPECT_EQ(*r.best.first_shot, 4);
  EXPECT_EQ(r.shots_residual, 0);
  EXPECT_LT(std::abs(r.residual), 0.1e-3) << "s " << r.best.s << " l " << r.best.length;
  EXPECT_NEAR(r.objective, std::pow(r.residual / o.location_tolerance, 2), 1e-12);
  // Scan: 3 s x 4 alpha x 3 l (0.05, 0.1 and 0.2 mm); no set launched twice.
  int scanned = 0, single_shot = 0;
  for (const auto& c : r.samples) {
    scanned += c.stage == "scan";
    single_shot += c.first_shot == 1;
  }
  EXPECT_EQ(scanned, 36);
  EXPECT_GT(single_shot, 0);
  EXPECT_EQ(model.launches, static_cast<int>(r.samples.size()));
  EXPECT_DOUBLE_EQ(r.samples[0].length, 0.05e-3);
  EXPECT_DOUBLE_EQ(r.samples[2].length, 0.2e-3);

  std::ifstream csv(r.csv);
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header,
            "stage,s,alpha,length,first_shot,location_x,residual_x,residual_shots,objective");
  // The first scanned set (s = 3, alpha = 1e-6) needs 8 shots: no fracture within 6.
  EXPECT_EQ(first, "scan,3,1e-06,5e-05,,,,,");
}

TEST(TwoTargetCalibration, TheObjectiveRefusesASingleShotFracture) {
  study::CalibrationOptions o;
  o.target = 7.6e-3, o.target_shots = 5, o.location_tolerance = 0.34e-3;
  study::CalibrationSample exact{3, 4e-6, 7.6e-3, "scan", 5};
  study::CalibrationSample one_shot{3, 4e-6, 7.6e-3, "scan", 1};
  study::CalibrationSample none{3, 4e-6, std::nullopt, "scan", std::nullopt};
  study::CalibrationSample off{3, 4e-6, 7.94e-3, "scan", 6};
  EXPECT_EQ(study::two_target_objective(exact, o), 0.0);
  EXPECT_TRUE(std::isinf(study::two_target_objective(one_shot, o)));
  EXPECT_TRUE(std::isinf(study::two_target_objective(none, o)));
  EXPECT_NEAR(study::two_target_objective(off, o), 2.0, 1e-9); // one tolerance and one shot
  o.target_shots = 1;
  EXPECT_EQ(study::two_target_objective(one_shot, o), 0.0);
}

TEST(TwoTargetCalibration, LengthIsRefusedForALocalCase) {
  const fs::path root = test::scratch_dir("two_target_local");
  fs::remove_all(root);
  auto o = options(root, "{regularization: {type: local}}");
  o.length_min = 0.05e-3, o.length_max = 0.2e-3, o.length_points = 3;
  Model model;
  try {
    study::calibrate(o, model.host(), stderr);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--length: the case's damage is local"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(model.launches, 0);
}
