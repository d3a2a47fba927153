// Runs external commands by argv (no shell): one and wait, or up to `jobs` at a time, each with
// its output in a log file; an interruption is forwarded to the running ones (issue 21).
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

/// The signal that asks a batch to stop (SIGINT, SIGTERM), 0 while none has come.
using InterruptPoll = std::function<int()>;

/// Runs every command, at most `jobs` at once, each in its own process group (a Ctrl-C on the
/// terminal reaches only this process); calls `done(index, exit_code)` as each finishes
/// (exit_code < 0: killed by signal -exit_code, or could not start). When `interrupt` reports a
/// signal, no further command starts, the signal is sent once to every running one that has not
/// received it already, and they are waited for. Returns that signal (0: every command ran);
/// commands never started get no `done`.
int run_commands(const std::vector<Command>& commands, int jobs,
                 const std::function<void(std::size_t, int)>& done,
                 const InterruptPoll& interrupt = {});

} // namespace shockfrac::study
