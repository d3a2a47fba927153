// A tiny study of two coarse 1D runs: the CSV has the right rows and columns, a second invocation
// skips both, a changed case reruns, and an invalid point is reported without stopping the others.
#include "core/error.hpp"
#include "io/study_file.hpp"
#include "study/study.hpp"
#include "support/file_text.hpp"
#include "support/study_host.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

const fs::path root = shockfrac::test::scratch_dir("study");

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

study::StudyReport run(const std::string& study_yaml) {
  write(root / "study.yaml", study_yaml);
  io::StudyOptions options = io::load_study(root / "study.yaml");
  options.dir = root / "out";
  std::FILE* log = std::fopen((root / "study.log").c_str(), "w");
  auto report = study::run_study(options, test::study_host(), log);
  std::fclose(log);
  return report;
}

const char* base_case = R"(name: tube
geometry: 1d
time: {end: 0.2 us}
fluid:
  grid: {min: [-1 mm], max: [1 mm], h: 0.1 mm}
  boundary: {far_field: outflow}
  initial: {type: riemann, left: {p: 10 MPa}, right: {p: 0.1 MPa}}
output: {every: 0 us}
)";

} // namespace

TEST(Study, RunsSkipsRerunsAndReportsFailures) {
  fs::remove_all(root);
  write(root / "base.yaml", base_case);
  const std::string study = "base: base.yaml\nvary:\n  fluid.grid.h: [0.1 mm, 0.05 mm]\n";
  auto first = run(study);
  EXPECT_EQ(first.completed, 2);
  EXPECT_EQ(first.failed, 0);
  auto csv = test::file_lines(first.csv);
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].substr(0, 33), "run,status,fluid.grid.h,damage.D_");
  EXPECT_EQ(csv[1].substr(0, 21), "0,completed,0.1 mm,,,");
  EXPECT_EQ(csv[2].substr(0, 22), "1,completed,0.05 mm,,,");
  EXPECT_NE(csv[1].find(",,"), std::string::npos); // no damage in a fluid-only run

  auto second = run(study);
  EXPECT_EQ(second.skipped, 2);
  EXPECT_EQ(second.completed, 0);
  EXPECT_EQ(test::file_lines(second.csv).size(), 3u);

  auto changed =
      run("base: base.yaml\nset: {time.end: 0.1 us}\nvary:\n  fluid.grid.h: [0.1 mm, 0.05 mm]\n");
  EXPECT_EQ(changed.completed, 2);
  EXPECT_EQ(changed.skipped, 0);

  auto failing = run("base: base.yaml\nvary:\n  fluid.grid.h: [0.1 mm, -1 mm, 0.05 mm]\n");
  EXPECT_EQ(failing.failed, 1);
  EXPECT_EQ(failing.completed + failing.skipped, 2);
  auto rows = test::file_lines(failing.csv);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].substr(0, 9), "1,failed,");
  EXPECT_NE(rows[2].find("fluid.grid.h: expected a positive spacing"), std::string::npos);
}

// Resume: a point whose folder holds no summary (the run was interrupted) and one whose stored
// summary says failed both run again; the completed one is skipped.
TEST(Study, ResumeRerunsAnInterruptedAndAFailedRun) {
  fs::remove_all(root);
  write(root / "base.yaml", base_case);
  const std::string study = "base: base.yaml\nvary:\n  fluid.grid.h: [0.1 mm, 0.05 mm, 0.04 mm]\n";
  const auto first = run(study);
  ASSERT_EQ(first.completed, 3);
  // Interrupted: the run folder exists, its summary does not.
  fs::remove(first.runs[0].point.folder / "summary.json");
  ASSERT_TRUE(fs::exists(first.runs[0].point.folder / "case.resolved.yaml"));
  // Failed: the stored summary of run 2 says so.
  const fs::path failed = first.runs[2].point.folder / "summary.json";
  nlohmann::json summary = nlohmann::json::parse(std::ifstream(failed));
  ASSERT_EQ(summary["status"], "completed");
  summary["status"] = "failed";
  summary["error"] = "solver diverged (written by the test)";
  write(failed, summary.dump(2));

  const auto resumed = run(study);
  EXPECT_EQ(resumed.completed, 2);
  EXPECT_EQ(resumed.skipped, 1);
  EXPECT_EQ(resumed.failed, 0);
  ASSERT_EQ(resumed.runs.size(), 3u);
  EXPECT_EQ(resumed.runs[0].status, study::RunStatus::completed);
  EXPECT_EQ(resumed.runs[1].status, study::RunStatus::skipped);
  EXPECT_EQ(resumed.runs[2].status, study::RunStatus::completed);
  EXPECT_TRUE(fs::exists(first.runs[0].point.folder / "summary.json"));
  const auto csv = test::file_lines(resumed.csv);
  ASSERT_EQ(csv.size(), 4u);
  for (std::size_t k = 1; k < csv.size(); ++k)
    EXPECT_NE(csv[k].find(",completed,"), std::string::npos) << csv[k];
}

TEST(Study, RefusesAKeyGivenTwiceOrBothSetAndVaried) {
  write(root / "base.yaml", base_case);
  auto message = [&](const std::string& text) {
    write(root / "twice.yaml", text);
    try {
      io::load_study(root / "twice.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("base: base.yaml\nvary:\n  time.end: [1 us]\n  time.end: [2 us]\n")
                .find("vary.time.end: the key is given twice"),
            std::string::npos);
  EXPECT_NE(message("base: base.yaml\nset:\n  time.end: 1 us\n  time.end: 2 us\n"
                    "vary:\n  fluid.grid.h: [1 mm]\n")
                .find("set.time.end: the key is given twice"),
            std::string::npos);
  EXPECT_NE(message("base: base.yaml\nset:\n  time.end: 1 us\nvary:\n  time.end: [2 us]\n")
                .find("'time.end' is both set and varied"),
            std::string::npos);
}

TEST(Study, ListValuesStayOnOneLine) {
  write(root / "base.yaml", base_case);
  write(root / "lists.yaml",
        "base: base.yaml\nvary:\n  fluid.grid.max:\n    - - 1 mm\n    - [2 mm]\n");
  const auto s = io::load_study(root / "lists.yaml");
  ASSERT_EQ(s.vary.size(), 1u);
  EXPECT_EQ(s.vary[0].values[0], "[1 mm]");
  EXPECT_EQ(s.vary[0].values[1], "[2 mm]");
}

TEST(Study, PointsAreTheProductOrTheZip) {
  io::StudyOptions o;
  o.dir = "d";
  o.vary = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
  auto product = study::study_points(o);
  ASSERT_EQ(product.size(), 6u);
  EXPECT_EQ(product[1].values[0].second, "1");
  EXPECT_EQ(product[1].values[1].second, "y");
  EXPECT_EQ(product[3].values[0].second, "2");
  o.vary[1].values.pop_back();
  o.zip = true;
  auto zipped = study::study_points(o);
  ASSERT_EQ(zipped.size(), 2u);
  EXPECT_EQ(zipped[1].values[1].second, "y");
  EXPECT_EQ(zipped[1].overrides.back(), "output.dir=d/runs/001");
}
