// What the driver needs of a simulated system (fluid only, solid only, or coupled): step it,
// sample it, write its fields, summarise it. Adapters in src/run/*_model.cpp implement it.
#pragma once

#include "core/error.hpp"
#include "core/state_archive.hpp"
#include "run/solid_layout.hpp"
#include "solid/solid_model.hpp"

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shockfrac::run {

/// One written field file, to be listed in the .pvd collection `collection`.
struct WrittenField {
  std::string collection; // e.g. "fluid", "solid" -> fields/fluid.pvd
  std::string file;       // relative to the fields/ folder
};

/// A line for the run's log that a model raised during a step (physics modules never print).
struct Notice {
  bool warning = false;
  std::string text;
};

/// Wall-clock seconds spent per part of a step, for the summary's performance block.
struct TimeShares {
  double fluid = 0, solid = 0, intersector = 0, load_transfer = 0;
  TimeShares& operator+=(const TimeShares& o) {
    fluid += o.fluid, solid += o.solid, intersector += o.intersector,
        load_transfer += o.load_transfer;
    return *this;
  }
};

/// One value a probe asks for: a field at a point (m).
struct ProbeSample {
  std::string_view field;
  std::array<double, 3> x{};
};

class PhysicsModel {
public:
  virtual ~PhysicsModel() = default;

  virtual double time() const = 0;
  /// Largest stable step from the current state (s).
  virtual double stable_dt() const = 0;
  /// Advances by dt; throws NumericalError (where, when, which field) if the state goes bad.
  virtual void advance(double dt) = 0;

  /// Scalar history columns (after t and dt) and their current values.
  virtual std::vector<std::string> history_columns() const = 0;
  virtual std::vector<double> history_values() const = 0;

  /// A probe field at a point (m); NaN where the field does not exist (outside the body, ...).
  virtual double probe(std::string_view field, const std::array<double, 3>& x) const = 0;
  /// Many probe values at once, in order (the driver asks once per output time; a distributed
  /// model answers them with one collective). The default asks probe() for each.
  virtual std::vector<double> probes(std::span<const ProbeSample> samples) const {
    std::vector<double> values;
    values.reserve(samples.size());
    for (const ProbeSample& s : samples) values.push_back(probe(s.field, s.x));
    return values;
  }

  /// Writes the field files of snapshot `index` into `dir`.
  virtual std::vector<WrittenField> write_fields(const std::filesystem::path& dir,
                                                 int index) const = 0;

  /// Adds the model's blocks (fluid, solid, damage, stress, fracture, energy, ...) to the summary.
  virtual void summarize(nlohmann::json& summary) const = 0;

  /// Work counters: fluid cell-stages and solid element-steps done so far, and time per part.
  virtual double fluid_cell_stages() const { return 0; }
  virtual double solid_element_steps() const { return 0; }
  virtual TimeShares time_shares() const { return {}; }
  /// Many shots (physics.md 6.4): the damage the body carries into the next shot (none without
  /// a solid).
  virtual std::optional<solid::DamageHistory> damage_history() const { return std::nullopt; }
  /// The notices raised since the last call (the driver logs them after every step).
  virtual std::vector<Notice> take_notices() { return {}; }

  /// Checkpoint (physics.md 6.6): everything that evolves, so that a model built from the same
  /// case and restored continues bit for bit (run/model_state.cpp).
  virtual void save_state(core::StateArchive&) const {
    throw InputError("output.checkpoint: this model cannot be checkpointed");
  }
  virtual void restore_state(const core::StateArchive&) {
    throw InputError("--restart: this model cannot be restored from a checkpoint");
  }
  /// What of the solid this rank's checkpoint holds (run/checkpoints.hpp writes it so).
  virtual SolidLayout solid_layout() const { return {}; }
};

} // namespace shockfrac::run
