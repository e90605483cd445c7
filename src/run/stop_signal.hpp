// Stop signals: SIGINT and SIGTERM ask the time loop to finish its step and write its outputs.
#pragma once

namespace freeboard::run {

// Installs the handlers; a second signal of the same kind ends the process at once.
void install_stop_handlers();
bool stop_was_requested();

}  // namespace freeboard::run
