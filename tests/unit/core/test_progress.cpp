// The progress line's durations and rates.
#include "core/progress.hpp"

#include <gtest/gtest.h>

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
