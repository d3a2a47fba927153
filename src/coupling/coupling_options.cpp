// validate() of the coupling options.
#include "coupling/coupling_options.hpp"

#include "core/error.hpp"

#include <fmt/format.h>

namespace shockfrac::coupling {

void validate(const StaggeredOptions& o) {
  if (o.min_gap_cells < 1 || o.min_gap_cells > 8)
    throw OptionError(
        "coupling.min_gap_cells",
        fmt::format("got {}, expected 1 (only closed pockets stay inactive) to 8 cells",
                    o.min_gap_cells));
}

} // namespace shockfrac::coupling
