// The error hierarchy: every shockfrac error is catchable as Error and keeps its message.
#include "core/error.hpp"

#include <gtest/gtest.h>

TEST(Error, InputErrorIsAnErrorWithItsMessage) {
  try {
    throw shockfrac::InputError("fluid.grid.h: expected a positive length, got '-1 mm'");
  } catch (const shockfrac::Error& e) {
    EXPECT_STREQ(e.what(), "fluid.grid.h: expected a positive length, got '-1 mm'");
    return;
  }
  FAIL() << "InputError was not caught as Error";
}
