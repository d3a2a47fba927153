// The study host of the tests: runs are `shockfrac run` of the built program (SHOCKFRAC_BINARY),
// plots the source tree's scripts, as the program's own host does beside its binary.
#pragma once

#include "study/process_pool.hpp"
#include "study/study_host.hpp"

namespace shockfrac::test {

inline study::StudyHost study_host() {
  study::StudyHost host;
  host.launch = [](const study::RunRequest& r) {
    std::vector<std::string> argv{
        SHOCKFRAC_BINARY, "run",    r.case_file.string(), "--out", r.folder.string(),
        "--overwrite",    "--quiet"};
    for (const auto& o : r.overrides) argv.insert(argv.end(), {"--set", o});
    return argv;
  };
  host.plot = [](const std::string& script, const std::vector<std::string>& arguments) {
    study::Command c;
    c.argv = {"/usr/bin/python3", std::string(SHOCKFRAC_SOURCE_DIR) + "/scripts/" + script};
    c.argv.insert(c.argv.end(), arguments.begin(), arguments.end());
    return study::run_command(c) == 0;
  };
  return host;
}

} // namespace shockfrac::test
