// A restart refuses (physics.md 6.6), naming the file: a truncated checkpoint, a flipped byte,
// another case's checkpoint, another thread count, a folder without checkpoint, and --set of a
// key other than time.end or output.*.
#include "restart_support.hpp"

#include <fstream>
#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

using namespace shockfrac;
using testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

const fs::path source = SHOCKFRAC_SOURCE_DIR;

/// A short fluid-only run that writes checkpoint 0 at its end, into a fresh `name` folder.
fs::path checkpointed_run(const std::string& name, const std::string& cfl = "0.5") {
  const fs::path dir = test::scratch_dir(name);
  fs::remove_all(dir);
  const auto r = test::shockfrac_run(
      test::with_sets({(source / "cases/free_pulse.yaml").string(), "--out", dir.string()},
                      {"fluid.grid.h=0.5 mm", "time.end=1 us", "time.cfl=" + cfl,
                       "output.checkpoint.every=1 us", "output.probes=[]"}),
      1);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir;
}

const std::string h5 = "checkpoint/checkpoint_0000.rank0000.h5";
const std::string manifest = "checkpoint/checkpoint_0000.json";

test::ChildResult restart(const fs::path& dir, std::vector<std::string> sets = {},
                          int threads = 1) {
  return test::shockfrac_run(test::with_sets({"--restart", dir.string()}, sets), threads);
}

} // namespace

TEST(DamagedCheckpoint, TruncatedFileIsRefusedNamingIt) {
  const fs::path dir = checkpointed_run("ckpt_truncated");
  fs::resize_file(dir / h5, fs::file_size(dir / h5) / 2);
  const auto r = restart(dir, {"time.end=2 us"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr((dir / h5).string()));
  EXPECT_THAT(r.err, HasSubstr("truncated"));
}

TEST(DamagedCheckpoint, FlippedByteIsRefusedNamingIt) {
  const fs::path dir = checkpointed_run("ckpt_flipped");
  {
    std::fstream f(dir / h5, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(std::streamoff(fs::file_size(dir / h5) / 2));
    char c = 0;
    f.read(&c, 1);
    f.seekp(std::streamoff(fs::file_size(dir / h5) / 2));
    c = char(c ^ 0x10);
    f.write(&c, 1);
  }
  const auto r = restart(dir, {"time.end=2 us"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr((dir / h5).string()));
  EXPECT_THAT(r.err, HasSubstr("damaged"));
}

TEST(DamagedCheckpoint, ForeignCaseThreadsAndPhysicsOverridesAreRefused) {
  const fs::path dir = checkpointed_run("ckpt_own");
  const fs::path other = checkpointed_run("ckpt_other", "0.4"); // another time.cfl
  fs::remove_all(dir / "checkpoint");
  fs::copy(other / "checkpoint", dir / "checkpoint");
  const auto foreign = restart(dir, {"time.end=2 us"});
  EXPECT_EQ(foreign.exit_code, 1) << foreign.err;
  EXPECT_THAT(foreign.err, HasSubstr((dir / manifest).string()));
  EXPECT_THAT(foreign.err, HasSubstr("another case"));

  const auto threads = restart(other, {"time.end=2 us"}, 2);
  EXPECT_EQ(threads.exit_code, 1) << threads.err;
  EXPECT_THAT(threads.err, HasSubstr((other / manifest).string()));
  EXPECT_THAT(threads.err, HasSubstr("OMP_NUM_THREADS=1"));

  const auto physics = restart(other, {"fluid.grid.h=0.4 mm"});
  EXPECT_EQ(physics.exit_code, 1) << physics.err;
  EXPECT_THAT(physics.err, HasSubstr("fluid.grid.h=0.4 mm"));
  EXPECT_THAT(physics.err, HasSubstr("only time.end and output.*"));

  fs::remove_all(other / "checkpoint");
  const auto none = restart(other, {"time.end=2 us"});
  EXPECT_EQ(none.exit_code, 1) << none.err;
  EXPECT_THAT(none.err, HasSubstr("no complete checkpoint"));
}

TEST(DamagedCheckpoint, AnotherBuildRestartsWithAWarningNamingWhatDiffers) {
  const fs::path dir = checkpointed_run("ckpt_build");
  auto m = nlohmann::json::parse(test::file_text(dir / manifest));
  ASSERT_TRUE(m.contains("build")) << m.dump(1);
  EXPECT_FALSE(m["build"].value("commit", "").empty());
  EXPECT_TRUE(m["build"].contains("compiler"));
  m["build"]["commit"] = "0123abc";
  std::ofstream(dir / manifest) << m.dump(2);
  const auto r = restart(dir, {"time.end=1.5 us"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::file_text(dir / "log.txt"),
              HasSubstr("written by another build: commit \"0123abc\""));
}

TEST(DamagedCheckpoint, CheckpointKeysAreValidated) {
  const fs::path dir = test::scratch_dir("ckpt_keys");
  fs::remove_all(dir);
  const auto r = test::shockfrac_run(
      test::with_sets({(source / "cases/free_pulse.yaml").string(), "--out", dir.string()},
                      {"output.checkpoint.every=-1 us"}),
      1);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("output.checkpoint.every"));
  EXPECT_THAT(r.err, HasSubstr("non-negative"));
  const auto w = test::shockfrac_run(
      test::with_sets({(source / "cases/free_pulse.yaml").string(), "--out", dir.string()},
                      {"output.checkpoint.wall=-30 min"}),
      1);
  EXPECT_EQ(w.exit_code, 1) << w.err;
  EXPECT_THAT(w.err, HasSubstr("output.checkpoint.wall"));
  const auto k = test::shockfrac_run(
      test::with_sets({(source / "cases/free_pulse.yaml").string(), "--out", dir.string()},
                      {"output.checkpoint={every: 1 us, evry: 2 us}"}),
      1);
  EXPECT_EQ(k.exit_code, 1) << k.err;
  EXPECT_THAT(k.err, HasSubstr("evry"));
}

TEST(DamagedCheckpoint, WallCheckpointsKeepTheLastTwo) {
  const fs::path dir = test::scratch_dir("ckpt_wall");
  fs::remove_all(dir);
  const auto r = test::shockfrac_run(
      test::with_sets({(source / "cases/free_pulse.yaml").string(), "--out", dir.string()},
                      {"fluid.grid.h=0.5 mm", "time.end=0.2 us", "output.checkpoint.wall=1 ns",
                       "output.probes=[]"}),
      1);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "checkpoint"))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 4u) << "a manifest and a file for each of the last two";
  EXPECT_THAT(names[0], testing::EndsWith(".json"));
  const int last = std::stoi(names[2].substr(11, 4));
  EXPECT_GT(last, 1) << "one checkpoint a step";
  EXPECT_THAT(test::file_text(dir / "log.txt"), HasSubstr("(output.checkpoint)"));
}
