// A tiny solid-only cylinder (4 x 4 mm, h = 0.1 mm, local damage, 3 us of a scaled
// em-lithotripter load) that calibrations run in a fraction of a second per shot.
#pragma once

#include <filesystem>
#include <fstream>

namespace shockfrac::test {

/// Writes ROOT/case.yaml (creating ROOT) and returns its path.
inline std::filesystem::path write_tiny_cylinder_case(const std::filesystem::path& root) {
  std::filesystem::create_directories(root);
  std::ofstream(root / "case.yaml") << R"(name: tiny
geometry: axisymmetric
time: {end: 3 us}
solid:
  body: {shape: cylinder, length: 4 mm, diameter: 4 mm}
  h: 0.1 mm
  damage: {regularization: {type: local}}
  load: {faces: proximal, waveform: {preset: em-lithotripter, scale: 0.6, truncate_tensile: true}}
output: {every: 0 us}
)";
  return root / "case.yaml";
}

} // namespace shockfrac::test
