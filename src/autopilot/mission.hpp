#pragma once
// The stored mission (ArduPilot AP_Mission): item 0 is home, items 1.. are the plan. Items keep the MAVLink
// command, frame and parameters; global frames are normalised to their float forms (5 -> 0, 6 -> 3, 11 -> 10),
// lat/lon in degrees. Also the executor's bookkeeping shared with the protocol (current item, DO_JUMP counters).
#include <cstdint>
#include <vector>

namespace skyweave::autopilot {

// MAV_CMD values the mission executor knows
namespace cmd {
inline constexpr uint16_t kNavWaypoint = 16;
inline constexpr uint16_t kNavLoiterUnlim = 17;
inline constexpr uint16_t kNavLoiterTurns = 18;
inline constexpr uint16_t kNavLoiterTime = 19;
inline constexpr uint16_t kNavReturnToLaunch = 20;
inline constexpr uint16_t kNavLand = 21;
inline constexpr uint16_t kNavTakeoff = 22;
inline constexpr uint16_t kDoJump = 177;
inline constexpr uint16_t kDoChangeSpeed = 178;
}  // namespace cmd

struct MissionItem {
  uint16_t command = cmd::kNavWaypoint;
  uint8_t frame = 0;  // MAV_FRAME, float forms
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  double x = 0, y = 0;  // lat/lon degrees for global frames
  float z = 0;          // altitude (m) in `frame`
  uint8_t autocontinue = 1;
};

/// True for commands that move the vehicle (NAV_*), which the executor waits on.
inline bool is_nav_command(uint16_t c) { return c <= 95; }  // MAV_CMD_NAV_LAST

/// Normalises a MAVLink frame: the _INT variants become their float forms.
inline uint8_t normalise_frame(uint8_t frame) {
  switch (frame) {
    case 5: return 0;
    case 6: return 3;
    case 11: return 10;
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
      if (is_nav_command(items[i].command)) return items[i].command == cmd::kNavTakeoff;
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
