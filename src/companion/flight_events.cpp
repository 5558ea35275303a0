#include "skyweave/companion/flight_events.hpp"

#include "skyweave/mavlink/enums.hpp"

namespace skyweave::companion {

bool airborne(const agent::VehicleState& s) {
  using mavlink::MavLandedState;
  return s.landed_state == mavlink::to_wire(MavLandedState::InAir) ||
         s.landed_state == mavlink::to_wire(MavLandedState::Takeoff) ||
         s.landed_state == mavlink::to_wire(MavLandedState::Landing);
}

std::vector<FlightEvent> FlightEventTracker::update(const agent::VehicleState& current) {
  std::vector<FlightEvent> out;
  if (!current.connected) return out;
  if (!last_) {
    last_ = current;
    airborne_ = current.armed && companion::airborne(current);
    return out;
  }
  const agent::VehicleState& previous = *last_;
  const std::string mode = agent::copter_mode_name(current.custom_mode);
  if (previous.custom_mode != current.custom_mode) out.push_back({"MODE", mode});
  if (!previous.armed && current.armed) out.push_back({"ARM", mode});
  if (!airborne_ && current.armed && companion::airborne(current)) {
    out.push_back({"TAKEOFF", mode});
    airborne_ = true;
  }
  const bool on_ground = current.landed_state == mavlink::to_wire(mavlink::MavLandedState::OnGround);
  if (airborne_ && (on_ground || !current.armed)) {
    out.push_back({"LAND", mode});
    airborne_ = false;
  }
  if (previous.armed && !current.armed) out.push_back({"DISARM", ""});
  last_ = current;
  return out;
}

}  // namespace skyweave::companion
