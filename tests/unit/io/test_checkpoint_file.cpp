// A StateArchive survives its HDF5 file bit for bit (doubles, structs, empty entries, text), its
// digest sees any change, entries are dropped and read by prefix, and a missing or cut file is an
// IOError naming it (physics.md 6.6).
#include "core/error.hpp"
#include "io/checkpoint_file.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <filesystem>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <limits>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {
struct Pod {
  double x;
  bool flag;
  std::uint32_t n;
};
} // namespace

TEST(CheckpointFile, RoundTripsEveryEntryBitForBit) {
  core::StateArchive a;
  const std::vector<double> values{1.0 / 3.0, -0.0, std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::infinity(), 5e-324};
  a.put("fluid.u0.0", values);
  a.put("empty", std::vector<double>{});
  a.put_value("pod", Pod{2.5, true, 7});
  a.put_text("json", R"({"k": [1, 2]})");
  std::optional<Pod> none;
  a.put_optional("maybe", none);
  const fs::path dir = test::scratch_dir("checkpoint_file");
  fs::create_directories(dir);
  io::write_state_file(dir / "a.h5", a);
  EXPECT_FALSE(fs::exists(dir / "a.h5.partial"));
  const core::StateArchive b = io::read_state_file(dir / "a.h5");
  EXPECT_EQ(a.digest(), b.digest());
  std::vector<double> back;
  b.get("fluid.u0.0", back);
  ASSERT_EQ(back.size(), values.size());
  EXPECT_EQ(0, std::memcmp(back.data(), values.data(), values.size() * sizeof(double)));
  EXPECT_TRUE(b.entry("fluid.u0.0").real);
  b.get("empty", back);
  EXPECT_TRUE(back.empty());
  EXPECT_EQ(b.value<Pod>("pod").n, 7u);
  EXPECT_EQ(b.text("json"), R"({"k": [1, 2]})");
  std::optional<Pod> maybe{Pod{}};
  b.get_optional("maybe", maybe);
  EXPECT_FALSE(maybe);
  EXPECT_THROW(b.value<double>("missing"), InputError);

  core::StateArchive c = b;
  c.put_value("pod", Pod{2.5, true, 8});
  EXPECT_NE(c.digest(), b.digest());
}

TEST(CheckpointFile, MissingOrCutFileIsAnIOErrorNamingIt) {
  const fs::path dir = test::scratch_dir("checkpoint_file_cut");
  fs::create_directories(dir);
  core::StateArchive a;
  a.put("x", std::vector<double>(1000, 1.0));
  io::write_state_file(dir / "a.h5", a);
  fs::resize_file(dir / "a.h5", fs::file_size(dir / "a.h5") / 2);
  try {
    io::read_state_file(dir / "a.h5");
    FAIL() << "a cut file was read";
  } catch (const IOError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr((dir / "a.h5").string()));
  }
  EXPECT_THROW(io::read_state_file(dir / "none.h5"), IOError);
}

// A replicated solid (run/checkpoints.hpp): ranks other than 0 drop its entries by prefix, and
// read only those entries back from rank 0's file.
TEST(CheckpointFile, EntriesAreDroppedAndReadByPrefix) {
  core::StateArchive a;
  for (const char* name : {"model.fluid.u0", "model.solid.u", "model.solid.v", "model.solidity",
                           "run.carried.D", "run.history"})
    a.put(name, std::vector<double>{1.0, 2.0});
  const fs::path dir = test::scratch_dir("checkpoint_file_prefix");
  fs::create_directories(dir);
  io::write_state_file(dir / "a.h5", a);
  const core::StateArchive shared =
      io::read_state_file(dir / "a.h5", {"model.solid.", "run.carried."});
  std::vector<std::string> names;
  for (const auto& [name, entry] : shared.entries()) names.push_back(name);
  EXPECT_THAT(names, testing::ElementsAre("model.solid.u", "model.solid.v", "run.carried.D"));
  a.erase_prefix("model.solid.");
  a.erase_prefix("run.carried.");
  names.clear();
  for (const auto& [name, entry] : a.entries()) names.push_back(name);
  EXPECT_THAT(names, testing::ElementsAre("model.fluid.u0", "model.solidity", "run.history"));
}
