// cli_study_host: the run's argv for `shockfrac run`, plots by scripts/*.py.
#include "cli_study_host.hpp"

#include "core/interrupt.hpp"
#include "plot_script.hpp"

namespace shockfrac::app {

study::StudyHost cli_study_host() {
  study::StudyHost host;
  host.launch = [](const study::RunRequest& r) {
    std::vector<std::string> argv{
        "/proc/self/exe", "run",    r.case_file.string(), "--out", r.folder.string(),
        "--overwrite",    "--quiet"};
    for (const auto& o : r.overrides) argv.insert(argv.end(), {"--set", o});
    return argv;
  };
  host.plot = run_plot_script;
  host.interrupted = core::pending_interrupt;
  return host;
}

} // namespace shockfrac::app
