// The plotting scripts (scripts/*.py, run by Debian's /usr/bin/python3 with matplotlib): where
// they are and how one is run, by argv through study::run_command (no shell).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shockfrac::app {

/// $SHOCKFRAC_SCRIPTS when set, else <folder of the program>/../share/shockfrac/scripts (the
/// build tree's copy, or the installed one).
std::filesystem::path scripts_dir();

/// The argv that runs `script` (a file name in scripts_dir()) with `arguments`.
std::vector<std::string> plot_script_argv(const std::string& script,
                                          const std::vector<std::string>& arguments);

/// Runs it, its output on the terminal; false (with a message on stderr when the script or
/// python is missing) when it did not succeed.
bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments);

} // namespace shockfrac::app
