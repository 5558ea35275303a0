#pragma once
// A real flight controller does not hand skyweave its event log, so the companion runtime derives the emulator's
// flight events (events.csv: MODE, ARM, TAKEOFF, LAND, DISARM) from what the vehicle reports over MAVLink:
// HEARTBEAT's armed flag and custom_mode, EXTENDED_SYS_STATE's landed_state (MAV_LANDED_STATE). They carry the time
// the agent saw the change, a little after the flight controller made it.
#include <optional>
#include <string>
#include <vector>

#include "skyweave/agent/mcu.hpp"

namespace skyweave::companion {

struct FlightEvent {
  std::string kind;    // as the emulator names them (src/autopilot/vehicle.cpp)
  std::string detail;  // the mode name for MODE, ARM, TAKEOFF and LAND
  bool operator==(const FlightEvent&) const = default;
};

/// MAV_LANDED_STATE IN_AIR, TAKEOFF or LANDING.
bool airborne(const agent::VehicleState& s);

class FlightEventTracker {
 public:
  /// The events since the previous report, in the order a flight has them: MODE before ARM (GUIDED, then arm),
  /// TAKEOFF, LAND before DISARM. The first connected report yields none (the state was learned, nothing changed);
  /// reports while the link is quiet (`connected == false`) yield none, and what changed meanwhile shows in the
  /// first report after. A copter that disarms while reported airborne has landed: LAND then comes with DISARM,
  /// even when EXTENDED_SYS_STATE (1 Hz by default) has not said so yet.
  std::vector<FlightEvent> update(const agent::VehicleState& current);
  /// Between a reported TAKEOFF and LAND.
  bool airborne() const { return airborne_; }

 private:
  std::optional<agent::VehicleState> last_;  // the last connected report
  bool airborne_ = false;
};

}  // namespace skyweave::companion
