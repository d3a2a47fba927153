// Test support for checkpoint and restart (physics.md 6.6): the CLI runs of a case into a
// folder (at a thread count, optionally stopped by a signal) and the comparison of two run
// folders file by file, bit for bit (summary.json without its wall times, performance and
// provenance).
#pragma once

#include "support/child_process.hpp"
#include "support/temp_dir.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace shockfrac::test {

namespace fs = std::filesystem;

inline std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// summary.json without what differs between any two runs (wall times, machine, start and end).
inline nlohmann::json comparable_summary(const fs::path& dir) {
  auto s = nlohmann::json::parse(file_text(dir / "summary.json"));
  s.erase("performance");
  s.erase("provenance");
  return s;
}

/// The files of a run folder that a run writes as results (not log.txt, not the checkpoints).
inline std::vector<fs::path> result_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), dir);
    const std::string top = rel.begin()->string();
    if (top == "log.txt" || top == "checkpoint" || top == "summary.json") continue;
    files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Every result file of `got` equals that of `want` byte for byte, and the same files exist.
inline void expect_same_outputs(const fs::path& want, const fs::path& got) {
  const auto a = result_files(want), b = result_files(got);
  EXPECT_EQ(a, b) << "the two runs wrote different files";
  for (const auto& f : a) {
    const bool same = fs::exists(got / f) && file_text(want / f) == file_text(got / f);
    EXPECT_TRUE(same) << f << " differs";
  }
  EXPECT_EQ(comparable_summary(want).dump(1), comparable_summary(got).dump(1));
}

struct CliRun {
  std::vector<std::string> args; // after "run"
  int threads = 1;
};

inline ChildResult shockfrac_run(const std::vector<std::string>& args, int threads,
                                 ChildOptions o = {}) {
  o.env.push_back({"OMP_NUM_THREADS", std::to_string(threads)});
  std::vector<std::string> all{"run"};
  all.insert(all.end(), args.begin(), args.end());
  all.push_back("--quiet");
  return run_program(all, o);
}

inline std::vector<std::string> with_sets(std::vector<std::string> args,
                                          const std::vector<std::string>& sets) {
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  return args;
}

} // namespace shockfrac::test
