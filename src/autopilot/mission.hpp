#pragma once
// The stored mission (ArduPilot AP_Mission): item 0 is home, items 1.. are the plan. Items keep the MAVLink
// command, frame and parameters; global frames are normalised to their float forms (5 -> 0, 6 -> 3, 11 -> 10),
// lat/lon in degrees. Also the executor's bookkeeping shared with the protocol (current item, DO_JUMP counters).
#include <cstdint>
#include <vector>

#include "skyweave/mavlink/enums.hpp"

namespace skyweave::autopilot {

using mavlink::is_nav_command;  // NAV_* commands, which the executor waits on

struct MissionItem {
  uint16_t command = mavlink::to_wire(mavlink::MavCmd::NavWaypoint);
  uint8_t frame = mavlink::to_wire(mavlink::MavFrame::Global);  // MAV_FRAME, float forms
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  double x = 0, y = 0;  // lat/lon degrees for global frames
  float z = 0;          // altitude (m) in `frame`
  uint8_t autocontinue = 1;
};

/// Normalises a MAVLink frame: the _INT variants become their float forms.
inline uint8_t normalise_frame(uint8_t frame) {
  using mavlink::MavFrame;
  switch (static_cast<MavFrame>(frame)) {
    case MavFrame::GlobalInt: return mavlink::to_wire(MavFrame::Global);
    case MavFrame::GlobalRelativeAltInt: return mavlink::to_wire(MavFrame::GlobalRelativeAlt);
    case MavFrame::GlobalTerrainAltInt: return mavlink::to_wire(MavFrame::GlobalTerrainAlt);
    default: return frame;
  }
}

struct Mission {
  static constexpr size_t kMaxItems = 724;  // ArduPilot's on-board storage limit for copter in SITL is similar

  std::vector<MissionItem> items;  // [0] = home placeholder
  uint16_t current = 0;            // item being executed (MISSION_CURRENT.seq)
  std::vector<int16_t> jump_done;  // DO_JUMP executions per item
  bool started = false;
  bool complete = false;
  uint32_t generation = 0;  // bumped on upload/clear, so AUTO restarts

  Mission() { items.resize(1); }
  uint16_t count() const { return static_cast<uint16_t>(items.size()); }
  bool has_nav() const {
    for (size_t i = 1; i < items.size(); ++i) {
      if (is_nav_command(items[i].command)) return true;
    }
    return false;
  }
  /// First NAV command is a takeoff (required to start AUTO armed on the ground).
  bool starts_with_takeoff() const {
    for (size_t i = 1; i < items.size(); ++i) {
      if (is_nav_command(items[i].command)) return items[i].command == mavlink::to_wire(mavlink::MavCmd::NavTakeoff);
    }
    return false;
  }
  void clear() {
    items.resize(1);
    current = 0;
    jump_done.clear();
    started = false;
    complete = false;
    ++generation;
  }
};

}  // namespace skyweave::autopilot
