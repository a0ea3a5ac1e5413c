#include "app/run/interrupt.hpp"

#include <csignal>
#include <initializer_list>

namespace fipsph {

namespace {
volatile std::sig_atomic_t requested = 0;  // written only by the handler (and tests)

extern "C" void onInterrupt(int signal) { requested = signal; }
}  // namespace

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
