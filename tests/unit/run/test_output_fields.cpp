// A run writes only the VTK arrays output.fields names, and history.csv gets peak_rss_MB only
// with output.history_memory (issue 19's soak; off by default, history.csv stays reproducible).
#include "io/case.hpp"
#include "run/driver.hpp"
#include "support/csv_columns.hpp"
#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

bool has_array(const std::string& vtk, const std::string& name) {
  return vtk.find("Name=\"" + name + "\"") != std::string::npos;
}

// A solid-only pulse on a thin bar, 1 us: a few hundred steps.
run::RunResult run_bar(const fs::path& dir, const std::vector<std::string>& sets) {
  std::vector<std::string> all{"output.dir=" + dir.string()};
  all.insert(all.end(), sets.begin(), sets.end());
  const auto options = io::parse_case(R"(
name: bar
geometry: axisymmetric
time: {end: 1 us}
solid:
  body: {length: 2 mm, diameter: 0.6 mm}
  h: 0.1 mm
  load: {faces: proximal, waveform: {preset: SW-A4}}
output: {every: 1 us}
)",
                                      "bar.yaml", all);
  fs::remove_all(dir);
  run::RunControl control;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  return run::run_case(options, control);
}

} // namespace

TEST(OutputFields, TheSnapshotHoldsOnlyTheNamedArrays) {
  const fs::path dir = test::scratch_dir("output_fields_some");
  const auto r = run_bar(dir, {"output.fields=[D, sigma1]"});
  ASSERT_TRUE(r.completed) << r.message;
  const std::string vtu = test::file_text(dir / "fields/solid_0001.vtu");
  EXPECT_TRUE(has_array(vtu, "D"));
  EXPECT_TRUE(has_array(vtu, "sigma1"));
  for (const char* dropped : {"stress", "displacement", "velocity", "eroded"})
    EXPECT_FALSE(has_array(vtu, dropped)) << dropped;
  const auto all = run_bar(test::scratch_dir("output_fields_all"), {});
  ASSERT_TRUE(all.completed) << all.message;
  const std::string full =
      test::file_text(test::scratch_dir("output_fields_all") / "fields/solid_0001.vtu");
  for (const char* kept : {"stress", "displacement", "velocity", "eroded", "D", "sigma1"})
    EXPECT_TRUE(has_array(full, kept)) << kept;
  EXPECT_GT(full.size(), vtu.size());
}

TEST(OutputFields, HistoryMemoryAddsThePeakRssColumn) {
  const fs::path on = test::scratch_dir("history_memory_on"),
                 off = test::scratch_dir("history_memory_off");
  ASSERT_TRUE(run_bar(on, {"output.history_memory=true"}).completed);
  ASSERT_TRUE(run_bar(off, {}).completed);
  EXPECT_EQ(test::read_csv(off / "history.csv").count("peak_rss_MB"), 0u);
  const auto rss = test::read_csv(on / "history.csv")["peak_rss_MB"];
  ASSERT_GT(rss.size(), 10u);
  EXPECT_GT(rss.front(), 1.0); // MB: the program itself
  for (std::size_t i = 1; i < rss.size(); ++i) EXPECT_GE(rss[i], rss[i - 1]) << "row " << i;
}
