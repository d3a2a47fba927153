// output.fields (io/case_options.hpp): the arrays of a VTK snapshot that the case asks for.
#pragma once

#include "io/vtk.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace shockfrac::run {

/// The fields of `all` named in `wanted`, in their order; an empty `wanted`: all of them.
inline std::vector<io::VtkField> selected_fields(std::vector<io::VtkField> all,
                                                 const std::vector<std::string>& wanted) {
  if (wanted.empty()) return all;
  std::erase_if(all, [&](const io::VtkField& f) {
    return std::find(wanted.begin(), wanted.end(), f.name) == wanted.end();
  });
  return all;
}

} // namespace shockfrac::run
