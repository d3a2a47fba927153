// `shockfrac study STUDY.yaml [--jobs N]`: run a parametric study (resumable).
#include "cli_study_host.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/study_file.hpp"
#include "study/study.hpp"

#include <cstdio>
#include <fmt/format.h>

namespace shockfrac::app {

void add_study_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("study", "Run a parametric study: a base case and keys to vary");
  auto file = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  cmd->add_option("study", *file, "Study file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--jobs", *jobs,
                  "Concurrent runs (default: the study's jobs, else the core count)");
  cmd->callback([file, jobs] {
    io::StudyOptions options = io::load_study(*file);
    if (*jobs > 0) options.jobs = *jobs;
    const auto report = study::run_study(options, cli_study_host(), stderr);
    std::printf("%s\n", report.csv.c_str());
    if (report.failed > 0)
      throw Error(fmt::format("{} of {} runs failed (listed in {})", report.failed,
                              report.runs.size(), report.csv.string()));
  });
}

} // namespace shockfrac::app
