// The files a run reads besides its case (traces, meshes), copied into the run folder as
// inputs/NAME so that the run's case.resolved.yaml runs again from there, wherever it is moved.
#pragma once

#include "io/case_options.hpp"

#include <filesystem>

namespace shockfrac::io {

/// The case with each trace and mesh path replaced by "inputs/NAME", relative to the run folder
/// (NAME: the file's name, made unique with _2, _3 ... when two inputs share one).
CaseOptions with_run_inputs(const CaseOptions& options);

/// Copies each input file of `options` to dir/inputs/NAME, named as with_run_inputs names it
/// (a file already in place, as when a run folder's own case is run again, is left alone).
void copy_run_inputs(const CaseOptions& options, const std::filesystem::path& dir);

} // namespace shockfrac::io
