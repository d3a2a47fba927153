// What a study needs from the program that drives it (design.md 6: apps/ provides it): the
// command line of one run, a way to draw a plot and whether the user asked it to stop. The library
// knows neither its CLI nor where the plotting scripts are.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shockfrac::study {

/// One run a study asks for: the case file, its --set overrides (output.dir among them) and the
/// folder the run writes (summary.json, case.resolved.yaml).
struct RunRequest {
  std::filesystem::path case_file;
  std::vector<std::string> overrides;
  std::filesystem::path folder;
};

/// The argv of a process that performs `request` (argv[0]: the program's path).
using RunLauncher = std::function<std::vector<std::string>(const RunRequest& request)>;

/// Runs a plotting script, named by its file name ("plot_study.py"), with its arguments; false
/// when it failed (having said why on stderr).
using PlotRunner =
    std::function<bool(const std::string& script, const std::vector<std::string>& arguments)>;

/// The SIGINT or SIGTERM the program received, 0 while none (empty: never interrupted).
using InterruptSource = std::function<int()>;

struct StudyHost {
  RunLauncher launch;
  PlotRunner plot;
  InterruptSource interrupted;
};

} // namespace shockfrac::study
