#pragma once
// Vehicle identity. A MavId is the scenario's vehicle id (1..65534); it is also the MAVLink system id
// when it fits in 1..255. kBroadcastId addresses every MAV on the network.
#include <cstdint>

namespace skyweave {

using MavId = uint16_t;
inline constexpr MavId kBroadcastId = 0xFFFF;

}  // namespace skyweave
