// Interrupting a run: SIGINT, SIGTERM and SIGHUP ask the run to stop after the step it is in
// (it then writes its last frame and its manifest with status `interrupted`, and the program
// exits 128 + the signal number); a second signal of the same kind ends the process at once
// (the handler is reset after the first). SIGPIPE is ignored, so a closed stdout (`| head`)
// does not kill a run: the run carries on and only the lost output is lost.
#pragma once

namespace fipsph {

// Installs the handlers (once per process; the CLI calls it before it runs anything).
void installInterruptHandlers();

// The signal that asked the run to stop, or 0.
[[nodiscard]] int interruptSignal();

// "SIGINT", "SIGTERM", "SIGHUP" (or "signal N").
[[nodiscard]] const char* signalName(int signal);

// For tests: as if `signal` had arrived (0 clears it).
void raiseInterruptForTest(int signal);

}  // namespace fipsph
