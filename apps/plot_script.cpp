// scripts_dir, run_plot_script: the scripts beside the program, python started by argv.
#include "plot_script.hpp"

#include "study/process_pool.hpp"

#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace shockfrac::app {

namespace fs = std::filesystem;

namespace {
constexpr const char* python = "/usr/bin/python3";
}

fs::path scripts_dir() {
  if (const char* dir = std::getenv("SHOCKFRAC_SCRIPTS"); dir && *dir) return dir;
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  return program.parent_path().parent_path() / "share" / "shockfrac" / "scripts";
}

std::vector<std::string> plot_script_argv(const std::string& script,
                                          const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{python, (scripts_dir() / script).string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return argv;
}

bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments) {
  study::Command command;
  command.argv = plot_script_argv(script, arguments);
  if (!fs::exists(command.argv[1])) {
    std::fprintf(stderr,
                 "shockfrac: no plotting script %s (SHOCKFRAC_SCRIPTS names their folder)\n",
                 command.argv[1].c_str());
    return false;
  }
  std::fflush(stdout);
  const int code = study::run_command(command);
  if (code == -127) std::fprintf(stderr, "shockfrac: could not start %s\n", python);
  return code == 0;
}

} // namespace shockfrac::app
