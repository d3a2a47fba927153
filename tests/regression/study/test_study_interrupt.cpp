// `shockfrac study --out DIR` stopped by SIGINT or SIGTERM (issue 21): the running point gets
// the signal and writes its interrupted summary, the study writes the partial study.csv, says
// how to resume and exits 130 or 143; the resumed study skips the finished point and reruns the
// interrupted and the unstarted ones.
#include "support/child_process.hpp"
#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <csignal>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

// Three 1D runs, one at a time; the middle one lasts long enough to be caught running.
fs::path write_study(const fs::path& root) {
  fs::create_directories(root);
  std::ofstream(root / "base.yaml") << R"(name: tube
geometry: 1d
time: {end: 0.05 us}
fluid:
  grid: {min: [-1 mm], max: [1 mm], h: 0.005 mm}
  boundary: {far_field: outflow}
  initial: {type: riemann, left: {p: 10 MPa}, right: {p: 0.1 MPa}}
output: {every: 0 us}
)";
  std::ofstream(root / "study.yaml")
      << "name: interrupted\nbase: base.yaml\njobs: 1\nvary:\n  time.end: [0.05 us, 200 us, "
         "0.05 us]\n";
  return root / "study.yaml";
}

void interrupt_and_resume(int signal, const std::string& name) {
  const fs::path root = test::scratch_dir(name);
  fs::remove_all(root);
  const fs::path study = write_study(root);
  const fs::path out = root / "custom_out";
  test::ChildOptions o;
  o.signal = signal;
  o.ready = [&] { return fs::exists(out / "runs/001/case.resolved.yaml"); };
  const auto r = test::run_program({"study", study.string(), "--out", out.string()}, o);
  EXPECT_EQ(r.exit_code, 128 + signal) << r.err;
  EXPECT_NE(r.err.find("to resume"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shockfrac study " + study.string() + " --out " + out.string()),
            std::string::npos)
      << r.err;
  const auto csv = test::file_lines(out / "study.csv");
  ASSERT_EQ(csv.size(), 4u) << r.err;
  EXPECT_EQ(csv[1].substr(0, 12), "0,completed,");
  EXPECT_EQ(csv[2].substr(0, 14), "1,interrupted,") << csv[2];
  EXPECT_EQ(csv[3].substr(0, 10), "2,not run,") << csv[3];
  const auto summary = nlohmann::json::parse(std::ifstream(out / "runs/001/summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_FALSE(fs::exists(out / "runs/002/summary.json"));

  // Resumed with a short middle run: the finished point is skipped, the others run.
  std::ofstream(study) << "name: interrupted\nbase: base.yaml\njobs: 1\nvary:\n  time.end: "
                          "[0.05 us, 0.1 us, 0.05 us]\n";
  const auto again = test::run_program({"study", study.string(), "--out", out.string()});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("3 runs, 2 to run (1 at a time), 1 already done"), std::string::npos)
      << again.err;
  EXPECT_NE(again.err.find("study: 2 completed, 1 skipped (unchanged), 0 failed"),
            std::string::npos)
      << again.err;
  for (const auto& line : test::file_lines(out / "study.csv"))
    if (line.substr(0, 3) != "run") EXPECT_NE(line.find(",completed,"), std::string::npos) << line;
}

} // namespace

TEST(StudyInterrupt, SigintStopsTheRunningPointAndTheStudyResumes) {
  interrupt_and_resume(SIGINT, "study_sigint");
}

TEST(StudyInterrupt, SigtermStopsTheRunningPointAndTheStudyResumes) {
  interrupt_and_resume(SIGTERM, "study_sigterm");
}

// A scheduler at its time limit signals every process of the job: the run that got SIGTERM
// itself must not get a second one from the study (that would end it without its summary).
TEST(StudyInterrupt, ARunSignalledDirectlyIsNotSignalledTwice) {
  const fs::path root = test::scratch_dir("study_scheduler");
  fs::remove_all(root);
  const fs::path study = write_study(root);
  // The middle run on 40,000 cells: it needs longer to finish its step and write its summary
  // than the study takes to pass a signal on.
  std::ofstream(study) << "name: scheduler\nbase: base.yaml\njobs: 1\nzip: true\nvary:\n"
                          "  time.end: [0.05 us, 200 us, 0.05 us]\n"
                          "  fluid.grid.h: [0.005 mm, 0.00005 mm, 0.005 mm]\n";
  const fs::path out = root / "out";
  const std::string folder = (out / "runs/001").string() + '\0'; // an argument of its own
  test::ChildOptions o;
  o.signal = SIGTERM;
  o.ready = [&] {
    if (!fs::exists(out / "runs/001/case.resolved.yaml")) return false;
    for (const auto& p : fs::directory_iterator("/proc")) { // the run's own process first
      std::ifstream cmdline(p.path() / "cmdline");
      std::string text((std::istreambuf_iterator<char>(cmdline)), {});
      if (text.find(folder) != std::string::npos && text.find("run") != std::string::npos)
        kill(std::stoi(p.path().filename().string()), SIGTERM);
    }
    return true;
  };
  const auto r = test::run_program({"study", study.string(), "--out", out.string()}, o);
  EXPECT_EQ(r.exit_code, 143) << r.err;
  ASSERT_TRUE(fs::exists(out / "runs/001/summary.json")) << r.err;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(out / "runs/001/summary.json"))["status"],
            "interrupted");
}

TEST(StudyInterrupt, OutChoosesTheFolder) {
  const fs::path root = test::scratch_dir("study_out");
  fs::remove_all(root);
  const fs::path study = write_study(root);
  std::ofstream(study) << "name: out\nbase: base.yaml\nvary:\n  time.end: [0.02 us]\n";
  const auto r = test::run_program({"study", study.string(), "--out", (root / "here").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(root / "here/study.csv"));
  EXPECT_TRUE(fs::exists(root / "here/runs/000/summary.json"));
  EXPECT_NE(r.out.find((root / "here/study.csv").string()), std::string::npos) << r.out;
}
