// The progress line's durations and rates, a restarted run's counted from its checkpoint.
#include "core/progress.hpp"

#include <chrono>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <thread>

using shockfrac::core::Progress;

TEST(Progress, DurationsInSecondsMinutesHours) {
  EXPECT_EQ(Progress::format_duration(12.3), "12 s");
  EXPECT_EQ(Progress::format_duration(200), "3 min 20 s");
  EXPECT_EQ(Progress::format_duration(3900), "1 h 05 min");
}

TEST(Progress, SlowRunsReadInSecondsPerStep) {
  EXPECT_EQ(Progress::format_rate(2500, 10), "250 steps/s");
  EXPECT_EQ(Progress::format_rate(25, 10), "2.5 steps/s");
  EXPECT_EQ(Progress::format_rate(159, 454), "2.86 s/step"); // the big 3D run
  EXPECT_EQ(Progress::format_rate(0, 0), "0 steps/s");
}

TEST(Progress, ARestartCountsItsRateFromTheCheckpoint) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  Progress progress(10e-6, Progress::Mode::plain, out);
  progress.resume_from(5e-6, 1000); // restarted at step 1000
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  progress.update(6e-6, 1020); // 20 steps in 0.1 s or more: 200 steps/s at most, not 10,000
  std::rewind(out);
  char text[512] = {};
  const std::size_t n = std::fread(text, 1, sizeof text - 1, out);
  std::fclose(out);
  const std::string line(text, n);
  const auto at = line.find(" steps/s");
  ASSERT_NE(at, std::string::npos) << line;
  const auto from = line.rfind(", ", at) + 2;
  const double rate = std::stod(line.substr(from, at - from));
  EXPECT_GT(rate, 0.0) << line;
  EXPECT_LE(rate, 200.0) << line;
  EXPECT_NE(line.find("step 1020"), std::string::npos) << line;
}
