// shockfrac command line: parses arguments and dispatches to the subcommands (apps/command_*.cpp).
#include "commands.hpp"
#include "core/error.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"shockfrac: shock waves in water hitting brittle solids (FIVER coupling)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SHOCKFRAC_VERSION);
  shockfrac::app::add_version_command(app);
  shockfrac::app::add_run_command(app);
  shockfrac::app::add_check_command(app);
  shockfrac::app::add_study_command(app);
  shockfrac::app::add_calibrate_command(app);
  shockfrac::app::add_waveform_command(app);
  shockfrac::app::add_mesh_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const shockfrac::Error& e) {
    std::fprintf(stderr, "shockfrac: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shockfrac: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
