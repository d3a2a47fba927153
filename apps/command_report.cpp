// `shockfrac report RUN_DIR [--out FILE]`: the run's self-contained HTML report.
#include "commands.hpp"
#include "run_report.hpp"

namespace shockfrac::app {

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Write RUN_DIR/report.html: one self-contained page on "
                                           "a run (summary, energy, history, profiles, damage)");
  struct Args {
    std::string dir, out;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("run_dir", args->dir, "A run's output folder")->required();
  cmd->add_option("--out", args->out, "The page to write (default: RUN_DIR/report.html)");
  cmd->callback([args] { write_run_report(args->dir, args->out); });
}

} // namespace shockfrac::app
