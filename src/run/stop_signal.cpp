// Stop signals: an async-signal-safe flag read by the time loop between steps.
#include "run/stop_signal.hpp"

#include <csignal>

namespace freeboard::run {

namespace {

volatile std::sig_atomic_t stop_requested = 0;

void on_stop(int signal_number) {
  if (stop_requested) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
  stop_requested = 1;
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  std::signal(SIGXFSZ, SIG_IGN);
}

bool stop_was_requested() { return stop_requested != 0; }

}  // namespace freeboard::run
