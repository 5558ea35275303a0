#pragma once
// The Copter shell's wiring: the Vehicle, the open links and the MAVLink services, each registered in the one
// message-id -> handler table (MessageRouter). Not a public header.
#include "channel.hpp"
#include "command_service.hpp"
#include "flight_commands.hpp"
#include "guided_targets.hpp"
#include "link_signing.hpp"
#include "message_router.hpp"
#include "mission_protocol.hpp"
#include "param_protocol.hpp"
#include "rc_input.hpp"
#include "skyweave/autopilot/copter.hpp"
#include "standard_modes.hpp"
#include "telemetry_service.hpp"
#include "time_sync.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {

struct Copter::Impl {
  explicit Impl(const CopterConfig& cfg);
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  Channel& open_channel(bool require_signing);
  void close_channel(int id);
  void step(SimTime now);

  Vehicle vehicle;
  Duration loop_period;
  ChannelSet channels;
  MessageRouter router;
  LinkSigning signing;
  CommandService commands;
  FlightCommands flight;
  TelemetryService telemetry;
  StandardModes standard_modes;
  ParamProtocol params;
  MissionProtocol mission;
  GuidedTargets guided;
  RcInput rc;
  TimeSync time_sync;
  /// The truth after the last step, copied out of the vehicle on the first read after it (truth_now()).
  const VehicleTruth& truth_now();
  /// The truth's position, velocity, armed and airborne, read straight from the vehicle.
  VehicleMotion motion() const;
  /// Some channel's inbox has bytes (set by Copter::receive): most loops no client sent anything, and step() then
  /// skips the walk over the channels. Cleared by receive_frames(), which empties every inbox.
  bool bytes_received = false;

 private:
  VehicleTruth truth;
  bool truth_stale = true;
  const char* truth_mode_name = nullptr;  // the mode-table name truth.mode_name was copied from
  [[gnu::noinline]] void receive_frames();  // out of step(): its common case is not to be called at all
  [[gnu::noinline]] void send_statustexts();
  /// The vehicle's notices and GUIDED's arrival (taken by the caller) as MAVLink messages.
  [[gnu::noinline]] void send_notices(bool guided_arrived);
  void broadcast_item_reached(uint16_t seq);
  /// Everything the step sends, then this step's frames to the wire.
  void send_outputs(SimTime now);
  // the rare cases of send_outputs(), kept out of it so that its common case (nothing to send) stays short
  [[gnu::noinline]] void send_heartbeat();
  /// Each channel's telemetry due at `now`, then its frames to the wire.
  [[gnu::noinline]] void emit_telemetry(SimTime now);
  void update_truth();
};

}  // namespace skyweave::autopilot
