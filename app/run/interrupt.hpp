// Interrupting the program, one policy for every command: SIGINT, SIGTERM and SIGHUP end it at
// once (exit 128 + the signal number, one line on stderr) unless a run is writing its output
// folder; then they ask the run to stop after the step it is in (it writes its last frame and
// its manifest with status `interrupted`, publishes, and the program exits 128 + the signal
// number). A second signal of the same kind ends the process at once (the handler is reset
// after the first). So scene reading, validation, set-up, growth and the gaps between an
// ablation's treatments end within a second, and a run never leaves a half-written folder.
// SIGPIPE is ignored, so a closed stdout (`| head`) does not kill a run: the run carries on and
// only the lost output is lost.
#pragma once

namespace fipsph {

// Installs the handlers (once per process; the CLI calls it before it runs anything).
void installInterruptHandlers();

// The signal that asked the run to stop, or 0.
[[nodiscard]] int interruptSignal();

// "SIGINT", "SIGTERM", "SIGHUP" (or "signal N").
[[nodiscard]] const char* signalName(int signal);

// While one exists, a signal is recorded for the run to act on after its step (see above).
class InterruptsDeferred {
 public:
  InterruptsDeferred();
  ~InterruptsDeferred();
  InterruptsDeferred(const InterruptsDeferred&) = delete;
  InterruptsDeferred& operator=(const InterruptsDeferred&) = delete;
};

// For tests: as if `signal` had arrived (0 clears it).
void raiseInterruptForTest(int signal);

}  // namespace fipsph
