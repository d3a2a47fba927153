// validate() of a waveform block: the one check of its values (io adds the path, file and line).
#include "waveform/waveform_spec.hpp"

#include "core/error.hpp"

#include <fmt/format.h>

namespace shockfrac::waveform {

void validate(const WaveformSpec& w) {
  if (w.beta < 1.0) throw OptionError("beta", fmt::format("expected beta >= 1, got {}", w.beta));
  if (w.t1 <= 0.0) throw OptionError("t1", fmt::format("expected t1 > 0, got {}", w.t1));
  if (w.duration <= 0.0) throw OptionError("duration", "expected a positive duration");
  if (w.p_max <= 0.0) throw OptionError("p_max", "expected a positive peak pressure");
  if (w.scale <= 0.0)
    throw OptionError("scale", fmt::format("expected a positive factor, got {}", w.scale));
}

} // namespace shockfrac::waveform
