// design.md 6: a failure on one rank stops every rank (the others would wait for it in their
// next collective), with this rank's message.
#pragma once

#include "par/communicator.hpp"

namespace shockfrac::run {

/// In a catch block: aborts every rank of `comm` with the current exception's exit code and
/// "shockfrac: rank R of N: <kind>: <message> (every rank stopped)".
[[noreturn]] void stop_every_rank(const par::Communicator& comm);

} // namespace shockfrac::run
