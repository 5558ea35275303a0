#pragma once
// What the Vehicle tells its MAVLink shell after a step, and the DO_CHANGE_SPEED overrides it keeps: the typed
// replacement for public "mailbox" fields (the shell drains notices with Vehicle::take_notices()).
#include <cstdint>
#include <vector>

namespace skyweave::autopilot {

/// Which speed DO_CHANGE_SPEED changes (its param1 "speed type": 0 airspeed and 1 ground speed are both horizontal
/// for a copter, 2 climb, 3 descent).
enum class SpeedAxis : uint8_t { Horizontal, Climb, Descent };

/// DO_CHANGE_SPEED overrides (m/s, 0 = none) of WPNAV_SPEED, WPNAV_SPEED_UP and WPNAV_SPEED_DN.
struct SpeedOverrides {
  double xy_m_s = 0.0, up_m_s = 0.0, dn_m_s = 0.0;
  void set(SpeedAxis axis, double speed_m_s) {
    switch (axis) {
      case SpeedAxis::Horizontal: xy_m_s = speed_m_s; return;
      case SpeedAxis::Climb: up_m_s = speed_m_s; return;
      case SpeedAxis::Descent: dn_m_s = speed_m_s; return;
    }
  }
};

/// Events since the shell last drained them, each turned into MAVLink by the shell.
struct VehicleNotices {
  std::vector<uint16_t> reached_items;   // MISSION_ITEM_REACHED, in order
  bool mission_current_changed = false;  // MISSION_CURRENT at once on every link
  bool home_changed = false;             // HOME_POSITION on every link
};

}  // namespace skyweave::autopilot
