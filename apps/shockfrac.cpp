// shockfrac command line: parses arguments and dispatches to the subcommands (apps/command_*.cpp).
#include "commands.hpp"
#include "core/error.hpp"
#include "core/error_exit.hpp"
#include "core/exit_codes.hpp"
#include "par/communicator.hpp"

#include <cstdio>
#include <exception>
#include <fmt/format.h>

int main(int argc, char** argv) {
  shockfrac::par::Session mpi(argc, argv); // one rank without mpirun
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
  shockfrac::app::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end with 0; every command-line mistake is an input error (not
    // CLI11's own codes 100-127).
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "shockfrac: error: %s (see shockfrac --help)\n", e.what());
    return shockfrac::exit_code::input_error;
  } catch (const shockfrac::Interrupted&) {
    // design.md 6: a signal stops every rank at the same step (after its checkpoint), so every
    // rank returns 128 + signal and MPI ends as usual; rank 0 reports it.
    const auto& world = shockfrac::par::Communicator::world();
    if (world.root()) return shockfrac::core::report_error(std::current_exception());
    return shockfrac::core::describe_error(std::current_exception()).code;
  } catch (...) {
    const auto& world = shockfrac::par::Communicator::world();
    if (world.size() == 1) return shockfrac::core::report_error(std::current_exception());
    // design.md 6: an error on one rank stops every rank (no hang), with that rank's message.
    const auto r = shockfrac::core::describe_error(std::current_exception());
    world.abort(r.code, fmt::format("shockfrac: rank {} of {}: {}: {}", world.rank(), world.size(),
                                    r.kind, r.message));
  }
  return shockfrac::exit_code::ok;
}
