// Case files (YAML with units) -> CaseOptions, with defaults from physics.md, --set overrides,
// errors that name file, line, key path, value and expectation, and the resolved case as YAML.
// The only place in shockfrac that knows YAML.
#pragma once

#include "io/case_options.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace shockfrac::io {

/// Reads a case file; `overrides` are "key.path=value" strings (value in YAML syntax) applied
/// before validation. Relative paths inside (traces, meshes) are resolved against the file's
/// folder.
CaseOptions load_case(const std::filesystem::path& file,
                      std::span<const std::string> overrides = {});

/// The same from text; `source` names it in messages and `base_dir` resolves relative paths.
CaseOptions parse_case(std::string_view yaml, std::string_view source,
                       std::span<const std::string> overrides = {},
                       const std::filesystem::path& base_dir = {});

/// Every parameter of a case, in SI with units: loading it again gives the same CaseOptions.
std::string resolved_case_yaml(const CaseOptions& options);

/// The closest of `candidates` to `word` if it is close enough to be a likely typo, else "".
std::string closest_key(std::string_view word, std::span<const std::string> candidates);

} // namespace shockfrac::io
