// Provenance (issue 19): summary.json names the build and the machine; `version --json` prints
// the build part.
#include "cli_cases.hpp"
#include "support/child_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using namespace shockfrac;

namespace {
void expect_non_empty(const nlohmann::json& p, const char* key) {
  ASSERT_TRUE(p.contains(key)) << key;
  if (p[key].is_string()) EXPECT_FALSE(p[key].get<std::string>().empty()) << key;
  if (p[key].is_number()) EXPECT_GT(p[key].get<double>(), 0) << key;
}
} // namespace

TEST(Provenance, SummaryNamesBuildAndMachine) {
  const auto dir = test::scratch_dir("cli_provenance");
  fs::remove_all(dir);
  const auto c = test::water_1d("provenance", 20, "0.1 us");
  const auto r = test::run_program({"run", c.string(), "--quiet", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  ASSERT_TRUE(s.contains("provenance"));
  const auto& p = s["provenance"];
  for (const char* key : {"version", "commit", "compiler", "build_type", "flags", "simd_target",
                          "cpu", "threads", "host", "start_time", "end_time", "case_hash"})
    expect_non_empty(p, key);
  EXPECT_TRUE(p["dirty"].is_boolean());
  EXPECT_EQ(p["threads"], s["performance"]["threads"]);
  EXPECT_EQ(p["start_time"].get<std::string>().size(), 20u); // 2026-12-17T13:43:28Z
  std::stringstream log;
  log << std::ifstream(dir / "log.txt").rdbuf();
  EXPECT_NE(log.str().find("build " + p["commit"].get<std::string>()), std::string::npos);
}

TEST(Provenance, VersionJsonPrintsTheBuild) {
  const auto r = test::run_program({"version", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"version", "commit", "compiler", "build_type", "flags", "simd_target"})
    expect_non_empty(j, key);
}
