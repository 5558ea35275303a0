#include "skyweave/companion/flight_events.hpp"

#include "skyweave/mavlink/enums.hpp"

namespace skyweave::companion {

bool airborne(const agent::VehicleState& s) {
  using mavlink::MavLandedState;
  return s.landed_state == mavlink::to_wire(MavLandedState::InAir) ||
         s.landed_state == mavlink::to_wire(MavLandedState::Takeoff) ||
         s.landed_state == mavlink::to_wire(MavLandedState::Landing);
}

std::vector<FlightEvent> flight_events(const agent::VehicleState& previous, const agent::VehicleState& current,
                                       bool first_report) {
  std::vector<FlightEvent> out;
  if (first_report || !current.connected) return out;
  const std::string mode = agent::copter_mode_name(current.custom_mode);
  if (previous.custom_mode != current.custom_mode) out.push_back({"MODE", mode});
  if (!previous.armed && current.armed) out.push_back({"ARM", mode});
  // landed_state 0 (MAV_LANDED_STATE_UNDEFINED) says nothing either way
  const bool known = previous.landed_state != 0 && current.landed_state != 0;
  if (known && !airborne(previous) && airborne(current)) out.push_back({"TAKEOFF", mode});
  if (known && airborne(previous) && !airborne(current)) out.push_back({"LAND", mode});
  if (previous.armed && !current.armed) out.push_back({"DISARM", ""});
  return out;
}

}  // namespace skyweave::companion
