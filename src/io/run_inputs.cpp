// Run inputs copied into the run folder (see run_inputs.hpp).
#include "io/run_inputs.hpp"

#include "core/error.hpp"

#include <fmt/format.h>
#include <string>
#include <utility>
#include <vector>

namespace shockfrac::io {
namespace {

namespace fs = std::filesystem;
constexpr const char* inputs_folder = "inputs";

// The case's input paths (traces, mesh), in a fixed order.
std::vector<std::string*> input_paths(CaseOptions& c) {
  std::vector<std::string*> paths;
  if (c.shock && !c.shock->waveform.trace.empty()) paths.push_back(&c.shock->waveform.trace);
  if (c.solid) {
    if (c.solid->body.shape == solid::BodyShape::gmsh && !c.solid->body.file.empty())
      paths.push_back(&c.solid->body.file);
    if (c.load.type == LoadType::surface_pressure && !c.load.waveform.trace.empty())
      paths.push_back(&c.load.waveform.trace);
  }
  return paths;
}

// (absolute source, inputs/NAME) per distinct input file.
std::vector<std::pair<std::string, std::string>> copies(CaseOptions c) {
  std::vector<std::pair<std::string, std::string>> list;
  for (std::string* path : input_paths(c)) {
    const fs::path source = fs::absolute(*path).lexically_normal();
    bool known = false;
    for (const auto& [s, name] : list) known = known || s == source.string();
    if (known) continue;
    std::string name = source.filename().string();
    for (int k = 2;; ++k) {
      bool taken = false;
      for (const auto& [s, n] : list)
        taken = taken || n == fmt::format("{}/{}", inputs_folder, name);
      if (!taken) break;
      name = fmt::format("{}_{}{}", source.stem().string(), k, source.extension().string());
    }
    list.emplace_back(source.string(), fmt::format("{}/{}", inputs_folder, name));
  }
  return list;
}

} // namespace

CaseOptions with_run_inputs(const CaseOptions& options) {
  CaseOptions c = options;
  const auto list = copies(options);
  for (std::string* path : input_paths(c)) {
    const std::string source = fs::absolute(*path).lexically_normal().string();
    for (const auto& [s, name] : list)
      if (s == source) *path = name;
  }
  return c;
}

void copy_run_inputs(const CaseOptions& options, const fs::path& dir) {
  for (const auto& [source, name] : copies(options)) {
    const fs::path target = dir / name;
    std::error_code ec;
    if (fs::exists(target) && fs::equivalent(source, target, ec)) continue;
    fs::create_directories(target.parent_path());
    fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
    if (ec)
      throw InputError(fmt::format("cannot copy the input '{}' into the run folder as '{}': {}",
                                   source, target.string(), ec.message()));
  }
}

} // namespace shockfrac::io
