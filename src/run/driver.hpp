// The simulation driver: owns the time loop of a run and its outputs (design.md 5): summary.json,
// history.csv, probes/*.csv, fields/ (VTK + .pvd), case.resolved.yaml, log.txt.
#pragma once

#include "core/progress.hpp"
#include "io/case_options.hpp"
#include "run/physics_model.hpp"

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace shockfrac::run {

struct RunControl {
  std::filesystem::path out_dir; // overrides output.dir when not empty
  bool overwrite = false;        // replace a folder that already holds a run
  core::Progress::Mode progress = core::Progress::Mode::automatic;
  bool echo_log = true;       // log lines also on stderr
  bool force = false;         // run even when the memory preflight says the case does not fit
  double memory_estimate = 0; // bytes, the preflight's peak estimate (summary.json), 0: none
  double memory_with_checkpoint = 0; // bytes, the same while a checkpoint is written
  /// Continue the run in out_dir from its latest checkpoint (physics.md 6.6; shockfrac run
  /// --restart): the outputs end equal to those of the run never interrupted.
  bool restart = false;
};

struct RunResult {
  bool completed = false; // false: stopped by a numerical failure or a signal (see message)
  int signal = 0;         // SIGINT or SIGTERM that stopped the run (status interrupted), else 0
  std::string message;
  std::filesystem::path dir;
  nlohmann::json summary;
};

/// Builds the model a case asks for (fluid only, solid only, or coupled).
/// `carried`: the damage of the previous shot of a sequence (physics.md 6.4), or null.
std::unique_ptr<PhysicsModel> make_model(const io::CaseOptions& options,
                                         const solid::DamageHistory* carried = nullptr);

/// Runs `model` to options.time.end, writing every output. Throws InputError for a bad output
/// folder; a NumericalError during the run ends it with completed = false and the outputs kept.
RunResult run_model(const io::CaseOptions& options, PhysicsModel& model, const RunControl& control);

/// make_model + run_model (with control.restart: restored from out_dir's latest checkpoint;
/// InputError for a foreign checkpoint, IOError for a damaged one, naming the file).
RunResult run_case(const io::CaseOptions& options, const RunControl& control);

} // namespace shockfrac::run
