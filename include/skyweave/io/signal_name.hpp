#pragma once
// The name a run's outputs give a stop signal (summary.json "signal", events.csv "interrupted"), for the emulator
// and the companion runtime alike.
#include <string>

namespace skyweave::io {

/// "SIGINT", "SIGTERM", "SIGHUP", ...; "signal N" for a number the C library cannot name.
std::string signal_name(int signal);

}  // namespace skyweave::io
