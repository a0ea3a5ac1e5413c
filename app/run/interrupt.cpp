#include "app/run/interrupt.hpp"

#include <csignal>
#include <initializer_list>

#include <unistd.h>

#include "app/io/output_lock.hpp"

namespace fipsph {

namespace {
volatile std::sig_atomic_t requested = 0;  // written only by the handler (and tests)
volatile std::sig_atomic_t deferring = 0;  // > 0 while a run writes its output folder

// Only async-signal-safe calls here: write(2) of a constant text, _exit(2).
void endNow(int signal) {
  const char* text = signal == SIGINT    ? "fipsph: interrupted by SIGINT (no run output was being written)\n"
                     : signal == SIGTERM ? "fipsph: interrupted by SIGTERM (no run output was being written)\n"
                                         : "fipsph: interrupted by SIGHUP (no run output was being written)\n";
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  (void)!::write(STDERR_FILENO, text, n);
  io::OutputLock::removeHeldFilesForExit();
  ::_exit(128 + signal);
}

extern "C" void onInterrupt(int signal) {
  if (deferring == 0) endNow(signal);
  requested = signal;
}
}  // namespace

InterruptsDeferred::InterruptsDeferred() { deferring = deferring + 1; }
InterruptsDeferred::~InterruptsDeferred() { deferring = deferring - 1; }

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // a second signal takes the default action: ends the process
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

int interruptSignal() { return requested; }

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

void raiseInterruptForTest(int signal) { requested = signal; }

}  // namespace fipsph
