// `shockfrac version [--json]`: the version and the build configuration.
#include "commands.hpp"
#include "run/provenance.hpp"

#include <cstdio>
#include <omp.h>

namespace shockfrac::app {

void add_version_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the version and build configuration");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "The build's provenance as JSON (commit, compiler, flags, ...)");
  cmd->callback([json] {
    const auto build = run::build_provenance();
    if (*json) {
      std::printf("%s\n", build.dump(2).c_str());
      return;
    }
    std::printf("shockfrac %s (OpenMP threads available: %d)\n", SHOCKFRAC_VERSION,
                omp_get_max_threads());
    std::printf("build %s%s, %s, %s, %s\n", build["commit"].get<std::string>().c_str(),
                build["dirty"].get<bool>() ? " (modified tree)" : "",
                build["compiler"].get<std::string>().c_str(),
                build["build_type"].get<std::string>().c_str(),
                build["flags"].get<std::string>().c_str());
  });
}

} // namespace shockfrac::app
