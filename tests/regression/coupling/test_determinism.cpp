// The same case gives the same answer twice (same build, same thread count): a coupled run that
// erodes (cases/validation-coarse at solid and fluid h = 0.2 mm, nonlocal damage, 10 us), run
// twice in two folders, has bit-identical physics in summary.json and history.csv.
#include "support/eroding_run.hpp"
#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <omp.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

TEST(Determinism, AnErodingCoupledRunRepeatsBitForBit) {
  const fs::path a = test::scratch_dir("determinism_a"), b = test::scratch_dir("determinism_b");
  const run::RunResult ra = test::eroding_coupled_run(a), rb = test::eroding_coupled_run(b);
  ASSERT_TRUE(ra.completed && rb.completed) << ra.message << rb.message;
  ASSERT_GT(ra.summary["fracture"]["eroded"].get<int>(), 20); // it went through erosion
  for (const char* block : {"damage", "stress", "fracture", "energy", "time", "coupling"})
    EXPECT_EQ(ra.summary[block], rb.summary[block]) << block;
  EXPECT_EQ(ra.summary["fluid"]["cavitation"], rb.summary["fluid"]["cavitation"]);
  EXPECT_EQ(test::file_text(a / "history.csv"), test::file_text(b / "history.csv"));
}

TEST(Determinism, TwoThreadsRepeatBitForBitAndFractureWhereOneThreadDoes) {
  // Issue 19 item 4: at 2 threads a run repeats itself bit for bit, and gives the same first
  // fracture as at 1 thread (the element sums run in a fixed order whatever the thread count;
  // the solid's small meshes run on one thread anyway, so the histories agree as well).
  const int threads = omp_get_max_threads();
  const fs::path one = test::scratch_dir("determinism_1t");
  omp_set_num_threads(1);
  const run::RunResult r1 = test::eroding_coupled_run(one);
  omp_set_num_threads(2);
  const fs::path a = test::scratch_dir("determinism_2a"), b = test::scratch_dir("determinism_2b");
  const run::RunResult ra = test::eroding_coupled_run(a), rb = test::eroding_coupled_run(b);
  omp_set_num_threads(threads);
  ASSERT_TRUE(r1.completed && ra.completed && rb.completed);
  for (const char* block : {"damage", "stress", "fracture", "energy", "time", "coupling"})
    EXPECT_EQ(ra.summary[block], rb.summary[block]) << block;
  EXPECT_EQ(test::file_text(a / "history.csv"), test::file_text(b / "history.csv"));
  EXPECT_EQ(ra.summary["fracture"]["first_time"], r1.summary["fracture"]["first_time"]);
  EXPECT_EQ(ra.summary["fracture"]["first_position"], r1.summary["fracture"]["first_position"]);
  EXPECT_EQ(ra.summary["fracture"]["location_x"], r1.summary["fracture"]["location_x"]);
}
