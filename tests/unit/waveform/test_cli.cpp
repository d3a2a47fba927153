// Smoke tests of `shockfrac waveform` (the built program, SHOCKFRAC_BINARY).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

namespace {

struct Run {
  int status;
  std::string out;
};

Run run(const std::string& args) {
  const std::string cmd = std::string(SHOCKFRAC_BINARY) + " waveform " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  return {pclose(pipe), out};
}

} // namespace

TEST(WaveformCli, PresetJsonHasTheDocumentedKeys) {
  const auto r = run("--preset SW-A4 --diameter 9.43mm --json");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"alpha", "beta", "t1", "duration", "p_max", "K", "p_min", "t_r",
                          "t_r_approx", "zero_crossing", "E_p", "E_p_tensile", "area"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["p_min"].get<double>(), -4.96e6, 1e4); // Table 2
  EXPECT_NEAR(j["E_p"].get<double>(), 15.3e-3, 0.01 * 15.3e-3);
  EXPECT_NEAR(j["area"].get<double>(), M_PI * 9.43e-3 * 9.43e-3 / 4, 1e-12);
}

TEST(WaveformCli, ParametersScaleAndTruncation) {
  const auto r =
      run("--alpha 2.3 --beta 5.8 --t1 0.00217 --duration 10us --p-max 20MPa --scale 1.5 "
          "--truncate-tensile --json");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["p_max"].get<double>(), 30e6, 1.0);
  EXPECT_EQ(j["p_min"].get<double>(), 0.0);
  EXPECT_EQ(j["E_p_tensile"].get<double>(), 0.0);
}

TEST(WaveformCli, TableAndCsv) {
  const auto t = run("--table --json");
  ASSERT_EQ(t.status, 0);
  EXPECT_EQ(nlohmann::json::parse(t.out).size(), 14u);
  const auto csv = (std::filesystem::temp_directory_path() / "shockfrac_cli_test.csv").string();
  ASSERT_EQ(run("--preset SW-A1 --csv " + csv + " --samples 101").status, 0);
  std::ifstream in(csv);
  std::string line;
  int lines = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,SW-A1_Pa");
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 101);
  std::filesystem::remove(csv);
}

TEST(WaveformCli, FitOfATraceFixture) {
  const auto r = run(std::string("fit ") + SHOCKFRAC_TEST_DATA + "/sw_a4_2ns.csv --json");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["alpha"].get<double>(), 2.3, 1e-3);
  EXPECT_NEAR(j["beta"].get<double>(), 5.8, 1e-3);
  EXPECT_NEAR(j["t1"].get<double>(), 0.00217, 1e-6);
}

TEST(WaveformCli, BadArgumentsExitNonZero) {
  for (const char* args :
       {"--duration -10us", "--beta 0.5", "--t1 0", "--p-max 20",
        "--trace " SHOCKFRAC_TEST_DATA "/trace_one_sample.csv",
        "--trace " SHOCKFRAC_TEST_DATA "/trace_nonincreasing.csv", "--preset SW-A1 --alpha 3"}) {
    SCOPED_TRACE(args);
    EXPECT_NE(run(args).status, 0);
  }
}

// The plot goes through scripts/plot_waveform.py beside the program (the build tree's copy), or in
// the folder SHOCKFRAC_SCRIPTS names: a folder without it fails the command.
TEST(WaveformCli, PlotScriptBesideTheProgramOrInShockfracScripts) {
  const auto png = std::filesystem::temp_directory_path() /
                   ("shockfrac_cli_plot_" + std::to_string(::getpid()) + ".png");
  std::filesystem::remove(png);
  ASSERT_EQ(run("--preset SW-A1 --samples 101 --plot " + png.string()).status, 0);
  EXPECT_GT(std::filesystem::file_size(png), 0u);
  std::filesystem::remove(png);
  ::setenv("SHOCKFRAC_SCRIPTS", SHOCKFRAC_TEST_DATA, 1); // a folder without the script
  const auto missing = run("--preset SW-A1 --samples 101 --plot " + png.string());
  ::unsetenv("SHOCKFRAC_SCRIPTS");
  EXPECT_NE(missing.status, 0);
  EXPECT_FALSE(std::filesystem::exists(png));
}

// Issue 21: `waveform fit` of a trace with a pre-trigger baseline warns (misfit above the
// documented level, with the onset hint); with --onset auto it reports the trimmed baseline; both
// print the fitted waveform as a YAML block for a case.
TEST(WaveformCli, FitWarnsOnAPoorMisfitAndPrintsAYamlBlock) {
  const std::string trace =
      std::string(SHOCKFRAC_TEST_DATA) + "/../../cases/traces/hydrophone_example.csv";
  const auto poor = run("fit " + trace);
  ASSERT_EQ(poor.status, 0);
  EXPECT_NE(poor.out.find("warning: the rms misfit"), std::string::npos) << poor.out;
  EXPECT_NE(poor.out.find("--onset auto"), std::string::npos) << poor.out;
  const auto good = run("fit " + trace + " --onset auto");
  ASSERT_EQ(good.status, 0);
  EXPECT_EQ(good.out.find("warning"), std::string::npos) << good.out;
  EXPECT_NE(good.out.find("trimmed baseline: 1 us (200 samples"), std::string::npos) << good.out;
  for (const char* line :
       {"waveform:\n", "  model: eq22\n", "  alpha: 1.4", "  duration: 10 us\n", "  p_max: 36."})
    EXPECT_NE(good.out.find(line), std::string::npos) << line << "\n" << good.out;
  const auto j = nlohmann::json::parse(run("fit " + trace + " --onset auto --json").out);
  EXPECT_TRUE(j["fit"]["warnings"].empty());
  EXPECT_EQ(j["fit"]["onset"]["trimmed_samples"], 200);
  EXPECT_NE(j["fit"]["yaml"].get<std::string>().find("model: eq22"), std::string::npos);
  // a trace without units is refused with the accepted forms
  EXPECT_NE(run(std::string("--trace ") + SHOCKFRAC_TEST_DATA + "/trace_no_units.csv").status, 0);
  EXPECT_EQ(run(std::string("--trace ") + SHOCKFRAC_TEST_DATA +
                "/trace_no_units.csv --time-unit us --pressure-unit MPa")
                .status,
            0);
}
