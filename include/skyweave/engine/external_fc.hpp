#pragma once
// An external flight controller in an emulated run (`fc: {connect: ...}` in the scenario): ArduPilot or PX4 SITL,
// hardware, or another skyweave's ground-station port. The engine never touches a socket: once per tick the io layer
// (io::ExternalFcLinks) hands over the bytes that arrived and takes the bytes to send. The agent's MCU talks to it
// exactly as to the built-in one, and the engine learns the vehicle's position, attitude, mode and armed state from
// the controller's own telemetry (GLOBAL_POSITION_INT, ATTITUDE, HEARTBEAT, EXTENDED_SYS_STATE; MAVLink common.xml).
#include <optional>
#include <string>
#include <vector>

#include "skyweave/core/geo.hpp"
#include "skyweave/core/ids.hpp"
#include "skyweave/engine/flight_controller.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::engine {

/// The engine's view of a vehicle from the frames its flight controller sends. Only frames from the expected
/// autopilot (system id `sysid`, component 1 = MAV_COMP_ID_AUTOPILOT1) count.
class ExternalFcTelemetry {
 public:
  /// `start` is the vehicle's start position (ground level, AMSL): positions are NED metres from it.
  ExternalFcTelemetry(uint8_t sysid, const GeoPoint& start);
  /// One frame from the flight controller, received at `now`; events (ARM, DISARM, MODE, TAKEOFF, LAND, FC_SYSID)
  /// are appended to `events`.
  void on_frame(const mavlink::Frame& f, SimTime now, std::vector<autopilot::FlightEvent>& events);
  const autopilot::VehicleTruth& state() const { return state_; }
  bool has_position() const { return has_position_; }
  /// The last reported position (nullopt before the first GLOBAL_POSITION_INT with a fix).
  std::optional<GeoPoint> position() const { return position_; }

 private:
  void on_heartbeat(const mavlink::Frame& f, SimTime now, std::vector<autopilot::FlightEvent>& events);
  void on_global_position(const mavlink::Frame& f);
  void on_attitude(const mavlink::Frame& f);
  void on_extended_sys_state(const mavlink::Frame& f);
  void on_sensors(const mavlink::Frame& f);
  void update_airborne(SimTime now, std::vector<autopilot::FlightEvent>& events);

  uint8_t sysid_;
  LocalFrame frame_;
  autopilot::VehicleTruth state_;
  bool has_position_ = false;
  std::optional<GeoPoint> position_;
  bool heartbeat_seen_ = false;
  bool ardupilot_ = false;          // HEARTBEAT.autopilot: custom_mode numbers are ArduCopter's (mode names known)
  uint8_t landed_state_ = 0;        // MAV_LANDED_STATE, 0 = never reported
  double relative_alt_m_ = 0.0;
  bool sysid_warned_ = false;
};

class ExternalFlightController final : public FlightController {
 public:
  /// `endpoint` is the scenario's text (for logs); `sysid` the system id the agent's MCU targets (the vehicle's).
  ExternalFlightController(MavId id, uint8_t sysid, std::string endpoint, const GeoPoint& start);

  // FlightController (engine phases)
  void add_own_frames(mavlink::FrameBuffer& to_fc) override;
  void from_agent(std::span<const uint8_t> bytes) override;
  void step(SimTime) override {}  // it runs on its own clock
  mavlink::FrameBuffer& to_agent() override { return to_agent_; }
  const autopilot::VehicleTruth& state() const override { return telemetry_.state(); }
  bool has_position() const override { return telemetry_.has_position(); }
  std::vector<autopilot::FlightEvent>& events() override { return events_; }

  // io side: called by the live link once per tick, between phases 2 and 3, at simulated time `now`
  MavId id() const { return id_; }
  const std::string& endpoint() const { return endpoint_; }
  /// Bytes that arrived from the flight controller (any framing; frames may be split across calls).
  void on_bytes_from_fc(std::span<const uint8_t> bytes, SimTime now);
  /// Moves the bytes to send to the flight controller into `out` (appended).
  void take_bytes_to_fc(std::vector<uint8_t>& out);
  /// The link came up or went down; logged in events.csv as FC_LINK with `detail`.
  void on_link_up(SimTime now, const std::string& detail);
  void on_link_lost(SimTime now, const std::string& detail);
  bool link_up() const { return link_up_; }
  const mavlink::Parser::Stats& parser_stats() const { return parser_.stats(); }

 private:
  MavId id_;
  uint8_t sysid_;
  std::string endpoint_;
  ExternalFcTelemetry telemetry_;
  mavlink::Parser parser_;
  mavlink::FrameBuffer to_agent_;
  std::vector<uint8_t> to_fc_;
  std::vector<autopilot::FlightEvent> events_;
  bool link_up_ = false;
  bool request_streams_ = false;  // set on each (re)connection, sent with the next phase 3
};

}  // namespace skyweave::engine
