// `shockfrac study STUDY.yaml [--out DIR] [--jobs N]`: run a parametric study (resumable; SIGINT
// and SIGTERM stop it with a partial study.csv and the command that resumes it).
#include "cli_study_host.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/study_file.hpp"
#include "study/study.hpp"

#include <cstdio>
#include <fmt/format.h>

namespace shockfrac::app {

void add_study_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("study", "Run a parametric study: a base case and keys to vary");
  struct Args {
    std::string file, out;
    int jobs = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("study", args->file, "Study file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out,
                  "Output folder (default: the study's dir, else out/studies/NAME)");
  cmd->add_option("--jobs", args->jobs,
                  "Concurrent runs (default: the study's jobs, else the core count)");
  cmd->callback([args] {
    io::StudyOptions options = io::load_study(args->file);
    if (args->jobs > 0) options.jobs = args->jobs;
    if (!args->out.empty()) options.dir = args->out;
    core::catch_interrupts();
    const auto report = study::run_study(options, cli_study_host(), stderr);
    if (report.signal) {
      std::fprintf(stderr, "study: to resume (finished runs are kept): shockfrac study %s%s\n",
                   args->file.c_str(), args->out.empty() ? "" : (" --out " + args->out).c_str());
      throw Interrupted(fmt::format("{} received: the study stopped with {} of {} runs done "
                                    "(partial table {})",
                                    core::signal_name(report.signal),
                                    report.completed + report.skipped, report.runs.size(),
                                    report.csv.string()),
                        report.signal);
    }
    std::printf("%s\n", report.csv.c_str());
    if (report.failed > 0)
      throw Error(fmt::format("{} of {} runs failed (listed in {})", report.failed,
                              report.runs.size(), report.csv.string()));
  });
}

} // namespace shockfrac::app
