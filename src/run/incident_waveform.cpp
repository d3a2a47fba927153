// incident_waveform: make_waveform of the case's shock block.
#include "run/incident_waveform.hpp"

namespace shockfrac::run {

std::optional<waveform::Waveform> incident_waveform(const io::CaseOptions& options) {
  if (!options.shock) return std::nullopt;
  return waveform::make_waveform(options.shock->waveform);
}

} // namespace shockfrac::run
