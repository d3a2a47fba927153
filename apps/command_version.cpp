// `shockfrac version`: the version and the build configuration.
#include "commands.hpp"

#include <cstdio>
#include <omp.h>

namespace shockfrac::app {

void add_version_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the version and build configuration");
  cmd->callback([] {
    std::printf("shockfrac %s (OpenMP threads available: %d)\n", SHOCKFRAC_VERSION,
                omp_get_max_threads());
  });
}

} // namespace shockfrac::app
