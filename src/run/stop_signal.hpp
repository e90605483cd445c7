// Stop signals: SIGINT and SIGTERM ask the time loop to finish its step and write its outputs.
//
// The handlers are installed as `freeboard run` begins, before its command line is parsed, so that a signal
// during the set-up (reading a large bed, filling 250,000 particles) is not the default death: the
// command checks the flag before it writes anything and the time loop before its first step. SIGXFSZ
// (a write past `ulimit -f`) is ignored, so that the write fails with EFBIG and an error message
// instead of a silent kill, and the last checkpoint, replaced only by a complete one, stays good.
#pragma once

namespace freeboard::run {

// Installs the handlers; a second signal of the same kind ends the process at once.
void install_stop_handlers();
bool stop_was_requested();

}  // namespace freeboard::run
