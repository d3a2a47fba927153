// Study files (YAML): base, set, vary, zip, plot, dir, jobs -> io::StudyOptions.
#pragma once

#include "io/study_options.hpp"

#include <filesystem>

namespace shockfrac::io {

/// Reads a study file; `base` and `dir` are resolved against the file's folder. InputError with
/// file, line and key for mistakes, as for case files.
io::StudyOptions load_study(const std::filesystem::path& file);

} // namespace shockfrac::io
