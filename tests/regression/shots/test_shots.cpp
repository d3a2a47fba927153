// Shot sequences (physics.md 6.4): a two-shot run equals two single shots chained by hand
// through the damage field, a stone keeps its cracks (wetted, water-filled) into the next shot,
// stop_at_fracture ends the sequence, and bad shot keys are refused.
#include "core/error.hpp"
#include "io/case.hpp"
#include "run/driver.hpp"
#include "support/csv_columns.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

const fs::path source = SHOCKFRAC_SOURCE_DIR;

run::RunControl quiet() {
  run::RunControl c;
  c.progress = core::Progress::Mode::quiet;
  c.echo_log = false;
  return c;
}

/// The S3 cylinder (solid only, h = 0.2 mm) under 2.5 x the transmitted SW-A4 pulse: it erodes
/// in the first shot and goes on eroding in the next.
io::CaseOptions solid_case(const fs::path& dir, std::vector<std::string> more = {}) {
  std::vector<std::string> set{"solid.h=0.2 mm", "solid.load.waveform.scale=2.5",
                               "output.every=5 us", "output.probes=[]",
                               "output.dir=" + dir.string()};
  set.insert(set.end(), more.begin(), more.end());
  return io::load_case(source / "cases/solid_pulse.yaml", set);
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

} // namespace

TEST(Shots, TwoShotSolidRunEqualsTwoShotsChainedByHand) {
  const fs::path tmp = test::scratch_dir("shots_chain");
  fs::remove_all(tmp);
  const auto sequence = run::run_case(solid_case(tmp / "seq", {"shots={count: 2}"}), quiet());
  ASSERT_TRUE(sequence.completed) << sequence.message;

  const io::CaseOptions one = solid_case(tmp / "first");
  auto first = run::make_model(one);
  const auto a = run::run_model(one, *first, quiet());
  const solid::DamageHistory carried = *first->damage_history();
  const io::CaseOptions two = solid_case(tmp / "second");
  auto second = run::make_model(two, &carried);
  const auto b = run::run_model(two, *second, quiet());

  const auto& shots = sequence.summary["shots"];
  ASSERT_EQ(shots.size(), 2u);
  EXPECT_EQ(shots[0]["D_avg"], a.summary["damage"]["D_avg"]);
  EXPECT_EQ(shots[1]["D_avg"], b.summary["damage"]["D_avg"]);
  EXPECT_EQ(shots[1]["eroded"], b.summary["fracture"]["eroded"]);
  EXPECT_EQ(shots[1]["fracture"]["first_time"], b.summary["fracture"]["first_time"]);
  EXPECT_GT(b.summary["damage"]["D_avg"].get<double>(), a.summary["damage"]["D_avg"].get<double>());
  EXPECT_EQ(sequence.summary["damage"]["D_avg_after_shot"][1], b.summary["damage"]["D_avg"]);
  EXPECT_EQ(sequence.summary["fracture"]["first_shot"], 1);
  // history.csv: "shot," then the single run's row, the time axis restarting in each shot.
  const auto seq = lines(tmp / "seq/history.csv"), h1 = lines(tmp / "first/history.csv"),
             h2 = lines(tmp / "second/history.csv");
  ASSERT_EQ(seq.size(), h1.size() + h2.size() - 1);
  EXPECT_EQ(seq[0], "shot," + h1[0]);
  for (std::size_t i = 1; i < h1.size(); ++i) ASSERT_EQ(seq[i], "1," + h1[i]) << i;
  for (std::size_t i = 1; i < h2.size(); ++i) ASSERT_EQ(seq[h1.size() - 1 + i], "2," + h2[i]) << i;
  // Fields of each shot in their own folder, each with its collection.
  for (const char* shot : {"shot_01", "shot_02"})
    EXPECT_TRUE(fs::exists(tmp / "seq/fields" / shot / "solid.pvd")) << shot;
}

TEST(Shots, StopAtFractureEndsTheSequenceAfterTheFirstErosion) {
  const fs::path tmp = test::scratch_dir("shots_stop");
  fs::remove_all(tmp);
  const auto r =
      run::run_case(solid_case(tmp / "run", {"shots={count: 3, stop_at_fracture: true}"}), quiet());
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.summary["shots"].size(), 1u);
  EXPECT_EQ(r.summary["fracture"]["first_shot"], 1);
  EXPECT_EQ(r.summary["time"]["shots"], 1);
  // The closing line of the log states the fracture result (issue 21).
  const auto log = lines(tmp / "run/log.txt");
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("; fractured in shot 1: first erosion at"), std::string::npos)
      << log.back();
}

TEST(Shots, ACoupledStoneKeepsItsWettedCracksIntoTheNextShot) {
  const fs::path tmp = test::scratch_dir("shots_coupled");
  fs::remove_all(tmp);
  const std::vector<std::string> set{"solid.h=0.2 mm",
                                     "fluid.grid.h=0.2 mm",
                                     "time.end=8 us",
                                     "output.every=8 us",
                                     "output.at=[]",
                                     "output.probes=[]",
                                     "coupling.min_gap_cells=1",
                                     "output.dir=" + (tmp / "one").string()};
  const io::CaseOptions o = io::load_case(source / "cases/validation-coarse.yaml", set);
  auto shot1 = run::make_model(o);
  const auto r1 = run::run_model(o, *shot1, quiet());
  ASSERT_TRUE(r1.completed) << r1.message;
  const solid::DamageHistory carried = *shot1->damage_history();
  std::size_t removed = 0;
  for (auto r : carried.removed) removed += r;
  ASSERT_GT(removed, 10u) << "the first shot must erode for this test";
  // The next shot starts at rest with the cracks open: the removed elements stay removed, the
  // crack faces are wetted (more load points than the intact stone), and the water in an open
  // crack is the ambient state of the new initial condition.
  auto intact = run::make_model(o);
  auto shot2 = run::make_model(o, &carried);
  const auto c2 = shot2->history_columns();
  const auto v2 = shot2->history_values(), v0 = intact->history_values();
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(c2.begin(), c2.end(), name) - c2.begin());
  };
  ASSERT_LT(col("eroded"), c2.size());
  EXPECT_EQ(v2[col("eroded")], static_cast<double>(removed));
  EXPECT_EQ(v2[col("D_avg")], r1.summary["damage"]["D_avg"].get<double>());
  nlohmann::json s0, s2;
  intact->summarize(s0);
  shot2->summarize(s2);
  EXPECT_GT(s2["fracture"]["area"].get<double>(), 0.0);
  // Elements still releasing at the end of the shot are removed too: the eroded count can only
  // grow. (The area, the faces between removed and intact elements, can shrink when a removed
  // element borders the crack on more faces than not: 1.52e-4 against 1.58e-4 m^2 here with
  // the second-order embedded wall of branch ebwall.)
  EXPECT_GE(s2["fracture"]["eroded"].get<double>(), r1.summary["fracture"]["eroded"].get<double>());
  // Water only where the stone was: the fresh initial condition fills every active cell, and a
  // removed element can only add fluid (at this resolution the cracks stay closed pockets).
  EXPECT_GE(v2[col("fluid_mass")], v0[col("fluid_mass")]);
  for (double v : v2) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(s2["fracture"]["occurred"], false); // nothing eroded in this shot yet
  EXPECT_EQ(v0[col("eroded")], 0.0);
}

TEST(Shots, BadShotKeysAreRefused) {
  const auto error = [](const std::string& yaml) {
    try {
      io::parse_case(yaml, "case.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string zero =
      error("geometry: axisymmetric\nshock: {}\nsolid: {}\nshots: {count: 0}\n");
  EXPECT_NE(zero.find("shots.count"), std::string::npos) << zero;
  EXPECT_NE(zero.find("at least 1"), std::string::npos) << zero;
  const std::string fluid = error("geometry: 1d\nshots: {count: 2}\n");
  EXPECT_NE(fluid.find("need a solid"), std::string::npos) << fluid;
  const std::string typo =
      error("geometry: axisymmetric\nshock: {}\nsolid: {}\nshots: {cout: 2}\n");
  EXPECT_NE(typo.find("did you mean 'count'?"), std::string::npos) << typo;
}
