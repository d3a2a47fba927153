// `shockfrac run CASE [--out DIR] [--set key=value ...] [--overwrite] [--force] [--quiet]
// [--report]`, and `shockfrac run --restart DIR [--set time.end=... | output.*=...]` (physics.md
// 6.6).
#include "commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/case.hpp"
#include "par/communicator.hpp"
#include "run/driver.hpp"
#include "run_report.hpp"

#include <cstdio>
#include <filesystem>
#include <fmt/format.h>

namespace shockfrac::app {
namespace {

/// A restart continues the same physics: only the end time and the outputs may change.
void refuse_restart_overrides(const std::vector<std::string>& set) {
  for (const auto& assignment : set) {
    std::string key = assignment.substr(0, assignment.find('='));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (key == "time.end" || key.starts_with("output.")) continue;
    throw InputError(fmt::format("--set '{}': a restart may change only time.end and output.* "
                                 "keys (the checkpoint holds the state of the case as it ran)",
                                 assignment));
  }
}

} // namespace

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a case: fluid only, solid only, or coupled");
  struct Args {
    std::string case_file, out, restart;
    std::vector<std::string> set;
    bool overwrite = false, quiet = false, plain = false, force = false, report = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("case", args->case_file, "Case file (YAML)")->check(CLI::ExistingFile);
  cmd->add_option("--restart", args->restart,
                  "Continue the run in DIR from its latest checkpoint (the case is DIR's "
                  "case.resolved.yaml; --set may change only time.end and output.*)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "Output folder (default: the case's output.dir)");
  cmd->add_option("--set", args->set, "Override a case key: key.path=value (repeatable)");
  cmd->add_flag("--overwrite", args->overwrite,
                "Replace an output folder that already holds a run");
  cmd->add_flag("--force", args->force,
                "Run even if the memory preflight estimates more than the memory available");
  cmd->add_flag("--quiet", args->quiet, "No progress line or log on the terminal");
  cmd->add_flag("--plain-progress", args->plain, "Periodic progress lines even on a terminal");
  cmd->add_flag("--report", args->report,
                "Write the run's report.html at the end (as `shockfrac report`)");
  cmd->callback([args] {
    if (args->restart.empty() == args->case_file.empty())
      throw InputError("run: give a case file, or --restart DIR to continue a run (not both)");
    if (!args->restart.empty()) {
      refuse_restart_overrides(args->set);
      if (!args->out.empty()) throw InputError("--out: a restart writes into its own folder");
    }
    const std::filesystem::path restart_dir = args->restart;
    const io::CaseOptions options = io::load_case(
        args->restart.empty() ? args->case_file : (restart_dir / "case.resolved.yaml").string(),
        args->set);
    run::RunControl control;
    control.out_dir = args->restart.empty() ? args->out : args->restart;
    control.restart = !args->restart.empty();
    control.overwrite = args->overwrite;
    control.force = args->force;
    control.progress = args->quiet   ? core::Progress::Mode::quiet
                       : args->plain ? core::Progress::Mode::plain
                                     : core::Progress::Mode::automatic;
    control.echo_log = !args->quiet;
    core::catch_interrupts();
    const run::RunResult result = run::run_case(options, control);
    // The report of a stopped run shows what was written; its failure does not fail the run.
    if (args->report && par::Communicator::world().root()) try {
        write_run_report(result.dir);
      } catch (const Error& e) {
        std::fprintf(stderr, "shockfrac: warning: %s\n", e.what());
      }
    if (result.signal)
      throw Interrupted(
          fmt::format("{} (outputs so far are in {})", result.message, result.dir.string()),
          result.signal);
    if (!result.completed)
      throw NumericalError(
          fmt::format("{} (outputs so far are in {})", result.message, result.dir.string()));
    if (par::Communicator::world().root())
      std::printf("%s\n", (result.dir / "summary.json").c_str());
  });
}

} // namespace shockfrac::app
