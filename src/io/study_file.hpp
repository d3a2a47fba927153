// Study files (YAML): base, set, vary, zip, plot, dir, jobs -> io::StudyOptions.
#pragma once

#include "io/study_options.hpp"

#include <filesystem>
#include <string_view>

namespace shockfrac::io {

/// Reads a study file; `base` and `dir` are resolved against the file's folder. InputError with
/// file, line and key for mistakes, as for case files.
io::StudyOptions load_study(const std::filesystem::path& file);

/// The same from text, as if read from `file` (which names it in messages and whose folder
/// resolves `base`).
io::StudyOptions parse_study(std::string_view yaml, const std::filesystem::path& file);

} // namespace shockfrac::io
