// What a study needs from the program that drives it (design.md 6: apps/ provides it): the
// command line of one run and a way to draw a plot. The library knows neither its CLI nor where
// the plotting scripts are.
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

struct StudyHost {
  RunLauncher launch;
  PlotRunner plot;
};

} // namespace shockfrac::study
