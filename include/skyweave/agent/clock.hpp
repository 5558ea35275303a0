#pragma once
// The agent's clock: the simulated instant the agent's code runs at. The runtime hands it to the MCU and its mission
// and parameter clients at construction, so what they send and time (COMMAND_LONG ack timeouts and retries, mission
// and parameter protocol timeouts, SET_POSITION_TARGET_GLOBAL_INT.time_boot_ms) is measured from the instant it
// happens, also when a mission sends between two batches of flight-controller frames.
#include <functional>

#include "skyweave/core/time.hpp"

namespace skyweave::agent {

using Clock = std::function<SimTime()>;

}  // namespace skyweave::agent
