#pragma once
// Vehicle identity. A MavId is the scenario's vehicle id (1..65534; 65535 is kBroadcastId, which addresses every
// MAV on the network). It names the MAV everywhere skyweave writes (events.csv, telemetry.csv, packets.csv,
// mav-<id>.tlog, summary.json). MAVLink 2 carries 8-bit system ids (MAVLink common.xml: 1..255), so each MAV's
// flight controller uses mavlink_sysid_of(id) on its links: the MAV id itself up to 255, above that the ids repeat
// (256 -> 1, 510 -> 255, 511 -> 1). The pair agent <-> flight controller is private to the MAV, and each MAV's
// ground-station TCP port carries that MAV only, so a repeated system id never meets its twin on one link.
#include <cstdint>

namespace skyweave {

using MavId = uint16_t;
inline constexpr MavId kBroadcastId = 0xFFFF;
/// The highest MAV id that is its own MAVLink system id.
inline constexpr MavId kMaxSysidMavId = 255;

/// The 8-bit MAVLink system id of MAV `id`'s flight controller: 1 + (id - 1) mod 255 (= id for ids 1..255).
constexpr uint8_t mavlink_sysid_of(MavId id) {
  return static_cast<uint8_t>(id <= kMaxSysidMavId ? id : 1 + (id - 1) % kMaxSysidMavId);
}

}  // namespace skyweave
