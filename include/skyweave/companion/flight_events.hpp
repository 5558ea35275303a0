#pragma once
// A real flight controller does not hand skyweave its event log, so the companion runtime derives the emulator's
// flight events (events.csv: MODE, ARM, TAKEOFF, LAND, DISARM) from what the vehicle reports over MAVLink:
// HEARTBEAT's armed flag and custom_mode, EXTENDED_SYS_STATE's landed_state (MAV_LANDED_STATE). They carry the time
// the agent saw the change, a little after the flight controller made it.
#include <string>
#include <vector>

#include "skyweave/agent/mcu.hpp"

namespace skyweave::companion {

struct FlightEvent {
  std::string kind;    // as the emulator names them (src/autopilot/vehicle.cpp)
  std::string detail;  // the mode name for MODE, ARM, TAKEOFF and LAND
  bool operator==(const FlightEvent&) const = default;
};

/// The events between two reports of one vehicle, in the order a flight has them: MODE before ARM (GUIDED, then
/// arm), TAKEOFF, LAND before DISARM. A change made while the link was down shows in the first report after it
/// (`previous` is then the last state seen before). The `first_report` yields none: nothing changed, the state was
/// learned; a report that only says the link went quiet (`current.connected == false`) yields none either.
std::vector<FlightEvent> flight_events(const agent::VehicleState& previous, const agent::VehicleState& current,
                                       bool first_report);

/// MAV_LANDED_STATE IN_AIR, TAKEOFF or LANDING.
bool airborne(const agent::VehicleState& s);

}  // namespace skyweave::companion
