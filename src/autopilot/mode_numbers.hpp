#pragma once
// ArduCopter flight-mode numbers (HEARTBEAT.custom_mode), defined once in skyweave/mavlink/copter_mode.hpp. The
// modes this autopilot implements, with their names, are the rows of the mode table (modes/mode_table.hpp).
#include "skyweave/mavlink/copter_mode.hpp"

namespace skyweave::autopilot {

using ModeNumber = mavlink::CopterMode;

}  // namespace skyweave::autopilot
