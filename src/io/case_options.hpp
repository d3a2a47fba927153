// A whole case: the typed option structs of every module plus time and output (design.md 1).
#pragma once

#include "core/geometry.hpp"
#include "coupling/coupling_options.hpp"
#include "fluid/fluid_options.hpp"
#include "solid/solid_options.hpp"
#include "waveform/waveform_spec.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shockfrac::io {

/// time.cfl, the fluid CFL number, lives in FluidOptions::cfl.
struct TimeOptions {
  double end = 10e-6; // s
  double dt = 0.0;    // s; > 0 forces a fixed step (checked against stability)
};

/// A line probe: n points from `from` to `to` (one point if n = 1), sampled `every` or `at`.
struct ProbeOptions {
  std::string name;
  std::vector<double> from; // m, one coordinate per dimension
  std::vector<double> to;   // m
  int n = 1;
  std::vector<std::string> fields;
  double every = 0.0;     // s; 0 = only at `at`
  std::vector<double> at; // s
};

/// The arrays a VTK snapshot can hold (output.fields): the fluid's .vtr cell arrays, then the
/// solid's .vtu point and cell arrays (velocity names both).
inline const std::vector<std::string> vtk_field_names{
    "p",      "rho",    "velocity", "active", "displacement",
    "stress", "sigma1", "D",        "eroded", "sigma_star"};

/// Checkpoints (physics.md 6.6): every `every` of simulated time (0: none) and every `wall` of
/// wall-clock time (0: none), and always on SIGTERM or SIGINT.
struct CheckpointOptions {
  double every = 0.0;   // s of simulated time
  double wall = 1800.0; // s of wall-clock time
};

struct OutputOptions {
  std::string dir;            // default: out/<name>
  double every = 0.5e-6;      // s between field snapshots; 0 = none
  std::vector<double> at;     // s, extra snapshot times
  double history_every = 0.0; // s between history rows; 0 = every step
  std::vector<ProbeOptions> probes;
  std::vector<std::string> fields; // VTK arrays to write (vtk_field_names); empty: all
  bool history_memory = false;     // history.csv gets peak_rss_MB (differs run to run: off)
  CheckpointOptions checkpoint{};
};

enum class LoadType { none, surface_pressure };

/// Solid-only runs (case key solid.load): a prescribed pressure history on named boundary faces.
struct LoadOptions {
  LoadType type = LoadType::none;
  std::string faces = "proximal"; // proximal | distal | lateral | wetted
  waveform::WaveformSpec waveform{};
};

/// Many shots (physics.md 6.4): identical shots, the damage carried from one to the next.
struct ShotOptions {
  int count = 1;                 // shots in the sequence
  bool stop_at_fracture = false; // end the sequence after the first shot that erodes an element
};

/// How a coupled run on several ranks holds its solid (design.md 6): each rank a METIS piece
/// (partitioned) or the whole body on every rank (replicated).
enum class SolidRanks : std::uint8_t { partitioned, replicated };

/// parallel: the distribution of a run on several ranks. solid: unset, partitioned.
struct ParallelOptions {
  std::optional<SolidRanks> solid;
};

struct CaseOptions {
  std::string name = "case";
  Geometry geometry = Geometry::axisymmetric;
  TimeOptions time{};
  fluid::FluidOptions fluid{};
  bool has_fluid = true;                    // false: a solid-only run (no fluid block)
  std::optional<solid::SolidOptions> solid; // none: a fluid-only run
  LoadOptions load{};                       // solid.load: the load of a solid-only run
  std::optional<fluid::ShockOptions> shock; // none: no incident wave
  coupling::StaggeredOptions coupling{};
  ShotOptions shots{};
  OutputOptions output{};
  ParallelOptions parallel{};
  /// parallel.solid with its default resolved.
  SolidRanks solid_ranks() const { return parallel.solid.value_or(SolidRanks::partitioned); }
};

} // namespace shockfrac::io
