// write_run_report: checks the run folder, then runs make_run_report.py by argv.
#include "run_report.hpp"

#include "core/error.hpp"
#include "plot_script.hpp"

#include <fmt/format.h>

namespace shockfrac::app {

void write_run_report(const std::filesystem::path& run_dir, const std::filesystem::path& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(run_dir / "summary.json", ec))
    throw InputError(fmt::format(
        "RUN_DIR: '{}' is not a run folder (expected a summary.json in it)", run_dir.string()));
  std::vector<std::string> arguments{run_dir.string()};
  if (!out.empty()) arguments.push_back(out.string());
  if (!run_plot_script("make_run_report.py", arguments)) {
    std::string command;
    for (const auto& a : plot_script_argv("make_run_report.py", arguments))
      command += (command.empty() ? "" : " ") + a;
    throw Error(
        fmt::format("the report of '{}' could not be written ({})", run_dir.string(), command));
  }
}

} // namespace shockfrac::app
