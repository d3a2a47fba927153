// Runs external commands by argv (no shell): one and wait, or up to `jobs` at a time, each with
// its output in a log file.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shockfrac::study {

struct Command {
  std::vector<std::string> argv;        // argv[0] is the program path
  std::filesystem::path log;            // stdout and stderr go here (empty: inherited)
  std::vector<std::string> environment; // extra NAME=value entries
};

/// Runs one command and waits for it: its exit code, -signal when killed, -127 when it could not
/// start.
int run_command(const Command& command);

/// Runs every command, at most `jobs` at once; calls `done(index, exit_code)` as each finishes
/// (exit_code < 0: killed by signal -exit_code, or could not start).
void run_commands(const std::vector<Command>& commands, int jobs,
                  const std::function<void(std::size_t, int)>& done);

} // namespace shockfrac::study
