#pragma once
// The built-in flight controller behind the FlightController interface: an autopilot::Copter and the channel the
// agent's MCU uses. It only forwards, so runs of built-in vehicles compute exactly what they did before.
#include "skyweave/engine/flight_controller.hpp"

namespace skyweave::engine {

class BuiltinFlightController final : public FlightController {
 public:
  explicit BuiltinFlightController(const autopilot::CopterConfig& config)
      : copter_(config), agent_channel_(copter_.open_channel()), to_agent_(copter_.outbox(agent_channel_)) {}

  void from_agent(std::span<const uint8_t> bytes) override { copter_.receive(agent_channel_, bytes); }
  void step(SimTime now) override { copter_.step(now); }
  bool step_and_report(std::span<const uint8_t> bytes, SimTime now, autopilot::VehicleMotion& motion) override {
    return copter_.step_and_report(agent_channel_, bytes, now, motion);
  }
  mavlink::FrameBuffer& to_agent() override { return to_agent_; }
  const autopilot::VehicleTruth& state() const override { return copter_.truth(); }
  autopilot::VehicleMotion motion() const override { return copter_.motion(); }
  bool has_position() const override { return true; }
  std::vector<autopilot::FlightEvent>& events() override { return copter_.events(); }
  autopilot::Copter* builtin() override { return &copter_; }

 private:
  autopilot::Copter copter_;
  autopilot::Copter::ChannelId agent_channel_;
  // read every tick: looked up once (a channel keeps its address while open, channel.hpp, and the agent's is never
  // closed) instead of the channel search outbox() does
  mavlink::FrameBuffer& to_agent_;
};

}  // namespace skyweave::engine
