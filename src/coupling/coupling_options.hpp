// Options of the fluid-solid coupling (case file `coupling:` block; physics.md 3.2, 3.5) and
// their validate().
#pragma once

namespace shockfrac::coupling {

/// How the state at the crossing is formed: W* (first order) or the enhanced W_mid.
enum class InterfaceOrder { first, second };

struct StaggeredOptions {
  InterfaceOrder order = InterfaceOrder::second; // case key coupling.flux
  double research_fraction = 0.25; // full re-intersection when the body moved this fraction of h
  int min_gap_cells = 4;           // fluid gaps (opened cracks) narrower than this stay inactive
  bool extrapolate_load = true;    // extrapolate q across sub-steps (second order when sub-cycled)
  // Wall velocity of the loads at their own time level (extrapolated from the last two half-step
  // velocities) instead of half a step behind: second order in time.
  bool predict_wall_velocity = true;
};

/// Throws OptionError (key coupling.*) for a value out of range.
void validate(const StaggeredOptions& options);

} // namespace shockfrac::coupling
