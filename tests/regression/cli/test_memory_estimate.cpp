// The memory preflight's estimate (run/memory_estimate.cpp) against the peak resident memory of
// the program running the case (wait4's ru_maxrss of the child): within 25 % for a fluid-only, a
// solid-only and a coupled case whose arrays outweigh the program itself.
#include "cli_cases.hpp"
#include "support/child_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using namespace shockfrac;

namespace {

void expect_estimate_within_25_percent(const std::string& name, const std::string& yaml) {
  const auto c = test::write_case(name, yaml);
  const auto dir = test::scratch_dir("memory_" + name);
  fs::remove_all(dir);
  const auto r = test::run_program({"run", c.string(), "--quiet", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  const double estimate = s["performance"]["memory_estimate_mb"].get<double>();
  EXPECT_NEAR(estimate, r.peak_rss_mb, 0.25 * r.peak_rss_mb) << name;
  EXPECT_GT(r.peak_rss_mb, 80) << name << ": the case's arrays should dominate";
  fs::remove_all(dir);
}

} // namespace

TEST(MemoryEstimate, FluidOnlyWithin25Percent) {
  // 163,000 axisymmetric cells.
  expect_estimate_within_25_percent("fluid", R"(
name: fluid
geometry: axisymmetric
time: {end: 0.02 us}
fluid:
  grid: {min: [-10 mm, 0 mm], max: [10 mm, 10 mm], h: 0.035 mm}
output: {every: 0.01 us}
)");
}

TEST(MemoryEstimate, SolidOnlyWithin25Percent) {
  // 61,000 triangles with the nonlocal average (l = 0.1 mm: about 40 neighbours each).
  expect_estimate_within_25_percent("solid", R"(
name: solid
geometry: axisymmetric
time: {end: 0.02 us}
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.04 mm
  load: {type: surface_pressure, faces: proximal, waveform: {preset: SW-A4, scale: 1.70}}
output: {every: 0.01 us}
)");
}

TEST(MemoryEstimate, CoupledWithin25Percent) {
  // 112,500 fluid cells and 61,000 triangles.
  expect_estimate_within_25_percent("coupled", R"(
name: coupled
geometry: axisymmetric
time: {end: 0.05 us}
fluid:
  grid: {min: [-6 mm, 0 mm], max: [14 mm, 9 mm], h: 0.04 mm}
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.04 mm
shock: {waveform: {preset: SW-A4}, front: -1 mm}
output: {every: 0.025 us}
)");
}
