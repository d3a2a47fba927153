// stop_every_rank (stop_every_rank.hpp).
#include "run/stop_every_rank.hpp"

#include "core/error_exit.hpp"

#include <fmt/format.h>

namespace shockfrac::run {

void stop_every_rank(const par::Communicator& comm) {
  const core::ErrorReport r = core::describe_error(std::current_exception());
  comm.abort(r.code, fmt::format("shockfrac: rank {} of {}: {}: {} (every rank stopped)",
                                 comm.rank(), comm.size(), r.kind, r.message));
}

} // namespace shockfrac::run
