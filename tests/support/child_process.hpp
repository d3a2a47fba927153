// Runs the built program (SHOCKFRAC_BINARY) as a child process: exit code, stderr text and the
// child's peak resident memory (wait4's ru_maxrss), optionally signalled after a delay.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

namespace shockfrac::test {

struct ChildResult {
  int exit_code = -1;   // 128 + signal when the child was killed by one
  std::string out, err; // its stdout and stderr
  double peak_rss_mb = 0;
};

struct ChildOptions {
  std::vector<std::pair<std::string, std::string>> env; // added to the environment
  int signal = 0;                                       // sent when `ready` returns true
  std::function<bool()> ready;                          // polled every 20 ms
};

inline ChildResult run_program(const std::vector<std::string>& args, const ChildOptions& o = {}) {
  const auto err_file = std::filesystem::temp_directory_path() /
                        ("shockfrac_child_" + std::to_string(::getpid()) + ".err");
  auto out_file = err_file;
  out_file.replace_extension(".out");
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    for (const auto& [k, v] : o.env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>(SHOCKFRAC_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(SHOCKFRAC_BINARY, argv.data());
    _exit(127);
  }
  ChildResult r;
  int status = 0;
  rusage usage{};
  pid_t done = 0;
  if (o.signal) {
    while ((done = wait4(pid, &status, WNOHANG, &usage)) == 0) {
      if (o.ready && o.ready()) {
        kill(pid, o.signal);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  if (done != pid) wait4(pid, &status, 0, &usage);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.peak_rss_mb = usage.ru_maxrss / 1024.0;
  auto read = [](const std::filesystem::path& file) {
    std::stringstream text;
    text << std::ifstream(file).rdbuf();
    std::filesystem::remove(file);
    return text.str();
  };
  r.err = read(err_file);
  r.out = read(out_file);
  return r;
}

} // namespace shockfrac::test
