#pragma once
// The signals that end a run or an agent cleanly (Ctrl-C, `kill`, a closed terminal): SIGINT, SIGTERM and SIGHUP
// set a flag the loop reads between ticks, so every output file is flushed and whole; SIGPIPE is ignored, so a
// peer that goes away is a write error (a lost link), not the end of the process.
#include <atomic>
#include <string>

#include "skyweave/io/signal_name.hpp"

namespace skyweave::apps {

void catch_stop_signals();
/// The stop signal received (0 when none yet); set from the signal handler.
const std::atomic<int>& stop_signal();
using io::signal_name;  // "SIGINT", "SIGTERM", "SIGHUP", ...
/// The documented exit status of a run ended by `signal`: 128 + its number (130 SIGINT, 143 SIGTERM, 129 SIGHUP).
inline int exit_status_for_signal(int signal) { return 128 + signal; }

}  // namespace skyweave::apps
