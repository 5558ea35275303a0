#pragma once
// Pilot input from MAVLink: RC_CHANNELS_OVERRIDE (RCMAP/RCn_MIN/MAX/TRIM scaling) and MANUAL_CONTROL (a ground
// station's virtual joystick). Overrides expire after RC_OVERRIDE_TIME, after which the sticks read as released
// (centred, throttle low), like SITL without a transmitter.
#include "message_router.hpp"

namespace skyweave::autopilot {

class Vehicle;

class RcInput {
 public:
  RcInput(Vehicle& vehicle, MessageRouter& router);
  RcInput(const RcInput&) = delete;
  RcInput& operator=(const RcInput&) = delete;

  /// Releases the sticks once the last override is older than RC_OVERRIDE_TIME (before the vehicle's update).
  /// Inline: it runs every step, and most vehicles have no override to expire.
  void expire() {
    if (*pilot_valid_) expire_stale();
  }

 private:
  void expire_stale();
  void rc_override(const mavlink::RcChannelsOverride& m);
  void manual_control(const mavlink::ManualControl& m);

  Vehicle& vehicle_;
  const bool* pilot_valid_;  // the vehicle's PilotInput::valid (the vehicle outlives this)
};

}  // namespace skyweave::autopilot
