// SIGINT and SIGTERM during a run: the first one is noted and the time loop stops at the end of
// the step (outputs and a summary with status interrupted kept); a second one ends the program.
#pragma once

namespace shockfrac::core {

/// Installs the handlers (once; `shockfrac run` does it before its time loop).
void catch_interrupts();

/// The signal received since catch_interrupts(), 0 if none.
int pending_interrupt();

/// "SIGINT", "SIGTERM" or "signal N".
const char* signal_name(int signal);

} // namespace shockfrac::core
