// study.csv carries the cavitation cut-off's counts (physics.md 6.3): a study over the model of
// a 1D tension film: the cut-off run completes with its clipped cell-stages and energy, the
// paper's model fails.
#include "io/study_file.hpp"
#include "study/study.hpp"
#include "support/study_host.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  for (std::stringstream s(line); std::getline(s, out.emplace_back(), ',');) {
  }
  out.pop_back();
  return out;
}

} // namespace

TEST(StudyCavitation, TheCsvHasTheCutoffCounts) {
  const fs::path root = shockfrac::test::scratch_dir("study_cavitation");
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "film.yaml") << R"(name: film
geometry: 1d
time: {end: 0.5 us}
fluid:
  grid: {min: [0 mm], max: [2 mm], h: 0.1 mm}
  boundary: {far_field: outflow}
  initial: {type: riemann, x0: 1 mm, left: {u: -900 m/s}, right: {u: 900 m/s}}
output: {every: 0 us}
)";
  std::ofstream(root / "study.yaml")
      << "base: film.yaml\nvary:\n  fluid.cavitation.model: [cutoff, none]\n";
  io::StudyOptions options = io::load_study(root / "study.yaml");
  options.dir = root / "out";
  std::FILE* log = std::fopen((root / "study.log").c_str(), "w");
  const auto report = study::run_study(options, test::study_host(), log);
  std::fclose(log);
  EXPECT_EQ(report.completed, 1);
  EXPECT_EQ(report.failed, 1);
  std::ifstream in(report.csv);
  std::string header, cutoff, none;
  std::getline(in, header);
  std::getline(in, cutoff);
  std::getline(in, none);
  const auto names = cells_of(header);
  const auto find = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << header;
    return std::size_t(it - names.begin());
  };
  const std::size_t count = find("fluid.cavitation.clipped_cell_stages");
  const std::size_t energy = find("fluid.cavitation.energy_added");
  const auto a = cells_of(cutoff);
  ASSERT_GT(a.size(), energy) << cutoff;
  EXPECT_EQ(a[1], "completed");
  EXPECT_GT(std::stod(a[count]), 0.0) << cutoff;
  EXPECT_GT(std::stod(a[energy]), 0.0) << cutoff;
  const auto b = cells_of(none);
  EXPECT_EQ(b[1], "failed") << none;
}
