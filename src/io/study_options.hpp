// A parametric study (issue 6): a base case, overrides for every run, and case keys to vary.
// What a study file says (io/study_file reads it; study/ runs it).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shockfrac::io {

/// One varied case key (a --set key path) and its values as YAML text ("0.03 mm", "{preset:
/// SW-A1}").
struct Variation {
  std::string key;
  std::vector<std::string> values;
};

struct PlotOptions {
  std::string x;              // a varied key or a summary key path (energy.E_p_tensile)
  std::vector<std::string> y; // summary key paths (damage.D_avg, stress.sigma_max.value)
};

struct StudyOptions {
  std::string name = "study";
  std::filesystem::path base;   // the base case file
  std::vector<std::string> set; // "key=value" applied to every run
  std::vector<Variation> vary;  // product of the lists, or zipped
  bool zip = false;
  std::vector<PlotOptions> plots;
  std::filesystem::path dir; // default: out/studies/<name>
  int jobs = 0;              // concurrent runs; 0 = number of cores
};

} // namespace shockfrac::io
