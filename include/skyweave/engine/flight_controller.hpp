#pragma once
// A MAV object's flight controller as the engine sees it: MAVLink bytes in and out on the agent's link (the
// paper's MCU link, MAVLink only), a call per tick, and the state the engine logs and gives the network model.
// Two kinds: the built-in autopilot::Copter, stepped by the engine, and an external one (ExternalFlightController,
// external_fc.hpp) that runs on its own clock and whose bytes the io layer carries.
#include <span>
#include <vector>

#include "skyweave/autopilot/copter.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/mavlink/frame.hpp"

namespace skyweave::engine {

class FlightController {
 public:
  virtual ~FlightController() = default;
  /// Frames of its own to send on the agent's link before the agent's (phase 3; logged with them). None by default.
  virtual void add_own_frames(mavlink::FrameBuffer& /*to_fc*/) {}
  /// Bytes the agent's MCU wrote this tick (phase 3).
  virtual void from_agent(std::span<const uint8_t> bytes) = 0;
  /// One loop period at `now` (phase 3; may run on a worker thread, so it touches only its own state).
  virtual void step(SimTime now) = 0;
  /// Phase 3's calls for one MAV in one: from_agent(bytes) when there are any, step(now), then motion() into
  /// `motion`; returns !events().empty(). One virtual call a loop instead of four (the built-in one overrides it).
  virtual bool step_and_report(std::span<const uint8_t> bytes, SimTime now, autopilot::VehicleMotion& motion) {
    if (!bytes.empty()) from_agent(bytes);
    step(now);
    motion = this->motion();
    return !events().empty();
  }
  /// Frames for the agent's MCU since the engine last cleared this buffer (read in phase 2). The same buffer for
  /// the flight controller's lifetime (the engine keeps its address).
  virtual mavlink::FrameBuffer& to_agent() = 0;
  /// What the engine knows of the vehicle: the built-in one's truth, an external one's last reported telemetry.
  /// position_ned_m is relative to the vehicle's start (scenario home + north_m/east_m, ground level).
  virtual const autopilot::VehicleTruth& state() const = 0;
  /// state()'s position, velocity, armed and airborne: what the engine reads every tick. The built-in one gives them
  /// without computing the attitude angles state() carries.
  virtual autopilot::VehicleMotion motion() const {
    const autopilot::VehicleTruth& s = state();
    return {s.position_ned_m, s.velocity_ned_m_s, s.armed, s.airborne};
  }
  /// False while an external flight controller has not reported a position yet (the built-in one always has one).
  virtual bool has_position() const = 0;
  /// Flight events since the engine last drained (cleared) this list.
  virtual std::vector<autopilot::FlightEvent>& events() = 0;
  /// The built-in autopilot (ground-station links attach to it); null for an external flight controller.
  virtual autopilot::Copter* builtin() { return nullptr; }
};

}  // namespace skyweave::engine
