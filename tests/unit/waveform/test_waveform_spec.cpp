// waveform::validate: a waveform block's values refused with keys relative to the block (it sits
// at shock.waveform and at solid.load.waveform; io adds the path).
#include "core/error.hpp"
#include "waveform/waveform_spec.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;

TEST(WaveformSpec, ValidateNamesTheKeyWithinTheBlock) {
  EXPECT_NO_THROW(waveform::validate(waveform::WaveformSpec{}));
  auto refused = [](auto edit) {
    waveform::WaveformSpec w;
    edit(w);
    try {
      waveform::validate(w);
    } catch (const OptionError& e) {
      return e.key() + ": " + e.message();
    }
    return std::string();
  };
  EXPECT_EQ(refused([](auto& w) { w.beta = 0.5; }), "beta: expected beta >= 1, got 0.5");
  EXPECT_EQ(refused([](auto& w) { w.t1 = 0; }), "t1: expected t1 > 0, got 0");
  EXPECT_EQ(refused([](auto& w) { w.duration = -1; }), "duration: expected a positive duration");
  EXPECT_EQ(refused([](auto& w) { w.p_max = 0; }), "p_max: expected a positive peak pressure");
  EXPECT_EQ(refused([](auto& w) { w.scale = -2; }), "scale: expected a positive factor, got -2");
}
