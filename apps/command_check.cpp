// `shockfrac check CASE [--set ...]`: validate a case and print what a run would use.
#include "commands.hpp"
#include "io/case.hpp"
#include "par/communicator.hpp"
#include "run/case_report.hpp"
#include "run/case_warnings.hpp"
#include "run/fluid_partition.hpp"
#include "run/partitioned_solid_run.hpp"

#include <cstdio>
#include <fmt/format.h>

namespace shockfrac::app {

void add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "check", "Validate a case and print its resolved parameters, sizes and time step");
  auto case_file = std::make_shared<std::string>();
  auto set = std::make_shared<std::vector<std::string>>();
  cmd->add_option("case", *case_file, "Case file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", *set, "Override a case key: key.path=value (repeatable)");
  auto ranks = std::make_shared<int>(0);
  cmd->add_option("--ranks", *ranks,
                  "Print the fluid's decomposition (or a solid-only case's partition) over this "
                  "many MPI ranks (default: the ranks check runs on)")
      ->check(CLI::PositiveNumber);
  cmd->callback([case_file, set, ranks] {
    const io::CaseOptions options = io::load_case(*case_file, *set);
    run::refuse_impossible_case(options);
    const int count = *ranks > 0 ? *ranks : par::Communicator::world().size();
    if (count > 1) run::refuse_on_several_ranks(options, count);
    const bool solid_pieces =
        count > 1 && options.solid &&
        (!options.has_fluid || options.solid_ranks() == io::SolidRanks::partitioned);
    const std::string decomposition =
        (options.has_fluid ? run::partition_report(options, count) : std::string()) +
        (solid_pieces ? run::solid_partition_report(options, count) : std::string());
    if (!par::Communicator::world().root()) return;
    std::printf("%s\n%s%s", io::resolved_case_yaml(options).c_str(),
                run::case_report(options).c_str(), decomposition.c_str());
    const auto warnings = run::case_warnings(options);
    for (const auto& w : warnings) std::printf("warning: %s\n", w.c_str());
    std::printf("\n%s: OK%s\n", case_file->c_str(),
                warnings.empty() ? ""
                                 : fmt::format(" ({} warning{})", warnings.size(),
                                               warnings.size() > 1 ? "s" : "")
                                       .c_str());
  });
}

} // namespace shockfrac::app
