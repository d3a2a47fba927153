// A calibration never runs a parameter set twice (issue 21): with runs that answer from an
// analytic location map (a shell writing summary.json), a compass search that moves away from
// its scanned start asks for that start again and gets the scan's sample, and every set is
// launched once.
#include "study/calibration.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <map>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

// The value of `key=` among the overrides of a run.
double override_value(const std::vector<std::string>& overrides, const std::string& key) {
  for (const auto& o : overrides)
    if (o.starts_with(key + "=")) return std::stod(o.substr(key.size() + 1));
  ADD_FAILURE() << "no override " << key;
  return 0;
}

// A hill of location (m) whose top, 7.5 mm at s = 3.3 and alpha = 4e-6, stays below the 7.6 mm
// target: no bracket, so the compass search runs.
double hill(double s, double alpha) {
  const double a = std::log(alpha / 4e-6);
  return 7.5e-3 - 1e-3 * ((s - 3.3) * (s - 3.3) + a * a);
}

} // namespace

TEST(CalibrationReuse, ASearchStepBackToAScannedPairIsNotRunAgain) {
  const fs::path root = test::scratch_dir("calibration_reuse");
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "case.yaml") << "name: reuse\ngeometry: axisymmetric\ntime: {end: 1 us}\n"
                                       "solid: {h: 0.5 mm, damage: {regularization: {type: "
                                       "local}}, load: {faces: proximal, waveform: {preset: "
                                       "SW-A4}}}\noutput: {every: 0 us}\n";
  std::map<std::pair<double, double>, int> launches;
  study::StudyHost host;
  host.launch = [&](const study::RunRequest& r) {
    const double s = override_value(r.overrides, "solid.damage.s");
    const double alpha = override_value(r.overrides, "solid.damage.alpha");
    ++launches[{s, alpha}];
    const std::string summary = fmt::format(
        R"({{"status": "completed", "fracture": {{"location_x": {:.17g}}}}})", hill(s, alpha));
    return std::vector<std::string>{"/bin/sh", "-c",
                                    fmt::format("mkdir -p '{0}' && printf '%s' '{1}' > "
                                                "'{0}/summary.json'",
                                                r.folder.string(), summary)};
  };
  host.plot = [](const std::string&, const std::vector<std::string>&) { return true; };

  study::CalibrationOptions o;
  o.base = root / "case.yaml";
  o.target = 7.6e-3;
  o.s_min = 3.0, o.s_max = 4.0, o.s_points = 3;
  o.alpha_min = 2e-6, o.alpha_max = 8e-6, o.alpha_points = 3;
  o.iterations = 2;
  o.dir = root / "out";
  o.jobs = 2;
  std::FILE* log = std::fopen((root / "log.txt").c_str(), "w");
  const auto r = study::calibrate(o, host, log);
  std::fclose(log);

  EXPECT_FALSE(r.bracketed);
  EXPECT_TRUE(r.searched);
  // The scan's start (3.5, 4e-6) is the closest scanned pair; the search moves to s = 3.25 and
  // then asks for 3.5 again: the scan's run answers.
  EXPECT_EQ(r.best.s, 3.25);
  EXPECT_GE(r.reused, 1);
  std::size_t total = 0;
  for (const auto& [pair, count] : launches) {
    EXPECT_EQ(count, 1) << "s = " << pair.first << ", alpha = " << pair.second;
    total += count;
  }
  EXPECT_EQ(total, r.samples.size());
  // 9 scanned, then per search batch at most 4 neighbours, of which the reused ones are not run.
  std::ifstream lines(root / "log.txt");
  int said = 0;
  for (std::string line; std::getline(lines, line);) {
    std::size_t n = 0, of = 0;
    if (std::sscanf(line.c_str(), "calibrate: search %*d: %zu of %zu sets already run", &n, &of) ==
        2)
      said += static_cast<int>(n);
  }
  EXPECT_EQ(said, r.reused);
}
