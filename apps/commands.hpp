// The subcommands of the shockfrac program; each lives in apps/command_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace shockfrac::app {

void add_version_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_waveform_command(CLI::App& app);
void add_mesh_command(CLI::App& app);
void add_report_command(CLI::App& app);

} // namespace shockfrac::app
