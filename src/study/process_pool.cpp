// run_command, run_commands: posix_spawn (output redirected to the log, if any), waitpid; the
// batch polls for an interruption and forwards it to its children.
#include "study/process_pool.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace shockfrac::study {
namespace {

pid_t spawn(const Command& c, bool own_group) {
  std::vector<char*> argv;
  for (const auto& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_storage;
  for (char** e = environ; *e; ++e) env_storage.emplace_back(*e);
  for (const auto& extra : c.environment) {
    const std::string name = extra.substr(0, extra.find('=') + 1);
    std::erase_if(env_storage, [&](const std::string& e) { return e.starts_with(name); });
    env_storage.push_back(extra);
  }
  std::vector<char*> envp;
  for (auto& e : env_storage) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!c.log.empty()) {
    std::filesystem::create_directories(c.log.parent_path());
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, c.log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  if (own_group) {
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), envp.data());
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Whether `pid` has a handler for `signal` now (Linux: the SigCgt mask of /proc/PID/status);
// empty when that cannot be read. A run's handler is reset by the first signal it receives
// (core/interrupt.hpp), so a clear bit means: not installed yet, or the signal already came.
std::optional<bool> catches(pid_t pid, int signal) {
  std::ifstream status(fmt::format("/proc/{}/status", pid));
  for (std::string line; std::getline(status, line);)
    if (line.starts_with("SigCgt:"))
      return (std::stoull(line.substr(7), nullptr, 16) >> (signal - 1) & 1u) != 0;
  return std::nullopt;
}

// The exit code of a waitpid status: the code, or -signal.
int exit_code(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

} // namespace

int run_command(const Command& command) {
  const pid_t pid = spawn(command, false);
  if (pid < 0) return -127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error(fmt::format("waitpid failed: {}", std::strerror(errno)));
  return exit_code(status);
}

int run_commands(const std::vector<Command>& commands, int jobs,
                 const std::function<void(std::size_t, int)>& done,
                 const InterruptPoll& interrupt) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  int stop = 0;
  const auto poll = [&] {
    if (!stop && interrupt) stop = interrupt();
    return stop;
  };
  // Each running command gets the signal once, when it catches it: one that received it already
  // (a scheduler signals every process of a job) must not get a second, which would end it before
  // its summary. One that still does not catch it 30 s after the stop gets it anyway.
  std::set<pid_t> forwarded;
  std::chrono::steady_clock::time_point stopped_at;
  while ((next < commands.size() && !poll()) || !running.empty()) {
    while (next < commands.size() && !poll() &&
           static_cast<int>(running.size()) < std::max(jobs, 1)) {
      const pid_t pid = spawn(commands[next], true);
      if (pid < 0)
        done(next, -127);
      else
        running[pid] = next;
      ++next;
    }
    if (running.empty()) continue;
    if (poll()) {
      const auto now = std::chrono::steady_clock::now();
      if (stopped_at == std::chrono::steady_clock::time_point{}) stopped_at = now;
      for (const auto& entry : running) {
        const pid_t pid = entry.first;
        if (forwarded.contains(pid)) continue;
        const auto handler = catches(pid, stop);
        if (!handler || *handler || now - stopped_at > std::chrono::seconds(30)) {
          kill(pid, stop);
          forwarded.insert(pid);
        }
      }
    }
    int status = 0;
    // Polled (not blocking) so that a signal arriving between two checks is seen within 20 ms.
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw Error(fmt::format("waitpid failed: {}", std::strerror(errno)));
    }
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t index = it->second;
    running.erase(it);
    done(index, exit_code(status));
  }
  return stop;
}

} // namespace shockfrac::study
