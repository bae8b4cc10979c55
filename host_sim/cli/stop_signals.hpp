// SIGINT/SIGTERM as a request to stop: the program finishes the step it is in and writes its
// files (marked interrupted). A second signal ends the process at once (the default action).
#pragma once

namespace mht::cli {

void install_stop_signals();
bool stop_requested();

}  // namespace mht::cli
