#pragma once
// MAVLink's standard-modes service (AVAILABLE_MODES 435, CURRENT_MODE 436, AVAILABLE_MODES_MONITOR 437): lets a
// ground station list the flight modes this flight controller really has instead of its built-in ArduCopter
// list (QGroundControl asks with REQUEST_MESSAGE(435, index) at connect; MAVLink "Standard Modes Protocol").
#include <cstdint>

#include "skyweave/mavlink/codec.hpp"

namespace skyweave::autopilot {

class Vehicle;

/// Sends AVAILABLE_MODES for mode `index` (1-based), or for every mode when index is 0. False (nothing sent)
/// for an index past the last mode.
bool send_available_modes(const Vehicle& v, uint32_t index, mavlink::Sender& sender, mavlink::FrameBuffer& out);
mavlink::CurrentMode make_current_mode(const Vehicle& v);
/// The set of modes never changes at run time, so the monitor's sequence number stays 0.
inline mavlink::AvailableModesMonitor make_available_modes_monitor() { return {}; }

}  // namespace skyweave::autopilot
