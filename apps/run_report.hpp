// The run report: RUN_DIR/report.html written by scripts/make_run_report.py (one self-contained
// page: case, energy, history, profiles, damage picture, performance).
#pragma once

#include <filesystem>

namespace shockfrac::app {

/// Writes run_dir/report.html (or `out`). InputError when run_dir holds no summary.json, Error
/// when the script fails (it names the command).
void write_run_report(const std::filesystem::path& run_dir, const std::filesystem::path& out = {});

} // namespace shockfrac::app
