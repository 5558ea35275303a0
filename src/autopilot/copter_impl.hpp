#pragma once
// Internals of the Copter shell shared by the protocol files (command_handler.cpp, guided_targets.cpp, ...):
// the per-client channel and the Impl that owns the Vehicle and the channels. Not a public header.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/autopilot/copter.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/mavlink/signing.hpp"
#include "telemetry_messages.hpp"
#include "telemetry_streams.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {

class ModeGuided;
class ModeAuto;

/// A mission upload in progress (one at a time, from one sender).
struct Upload {
  bool active = false;
  int channel = -1;
  uint8_t sysid = 0, compid = 0;
  uint16_t count = 0, next = 0;
  SimTime last_rx, last_request;
  std::vector<MissionItem> items;
};

/// One MAVLink client link.
struct Channel {
  Channel(int channel_id, uint8_t sysid) : id(channel_id), sender(sysid, 1) {}
  int id;
  mavlink::Parser parser;
  mavlink::Sender sender;
  mavlink::FrameBuffer outbox;          // frames produced during step(); moved (signed if need be) to `wire` at its end
  mavlink::FrameBuffer wire;            // what Copter::outbox() hands to the link
  std::vector<uint8_t> inbox;           // raw bytes received since the last step
  TelemetryStreams streams;
  std::vector<uint32_t> queued;         // messages requested (REQUEST_MESSAGE) to send this step
  uint8_t peer_sysid = 0, peer_compid = 0;
  bool legacy_request_warned = false;   // the one-time MISSION_REQUEST hint was sent
  bool param_sending = false;           // a PARAM_REQUEST_LIST download is in progress
  size_t param_next = 0;
  // signing (link_signing.cpp)
  bool require_signing = false;
  bool sign_outgoing = false;           // set by the first validly signed frame received
  uint8_t sign_link_id = 0;             // link id of the newest validly signed frame received
  uint64_t sign_last_10us = 0;          // timestamp of the last frame we signed (strictly increasing)
  SigningStats signing;
};

/// Where a command came from, for COMMAND_ACK.
struct CommandSource {
  Channel& channel;
  uint8_t sysid;
  uint8_t compid;
};

/// COMMAND_LONG and COMMAND_INT in one shape (COMMAND_LONG's param5/6 land in x/y as plain floats).
struct CommandRequest {
  uint16_t command = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  double x = 0, y = 0;  // COMMAND_INT: degrees (from degE7); COMMAND_LONG: param5/param6
  float z = 0;          // COMMAND_INT z / COMMAND_LONG param7
  uint8_t frame = 0;
  bool is_int = false;
};

struct Copter::Impl {
  explicit Impl(const CopterConfig& cfg) : config(cfg), vehicle(cfg), loop_period(Duration::from_hz(cfg.loop_rate_hz)) {}

  Channel* channel(int id);
  void step(SimTime now);
  void handle_frame(Channel& ch, const mavlink::Frame& f);
  bool addressed_to_us(uint8_t target_system, uint8_t target_component) const;
  /// `f` decoded as M when it targets this vehicle (its target_system/target_component), else nullopt.
  template <class M>
  std::optional<M> decode_addressed(const mavlink::Frame& f) const {
    auto m = mavlink::decode<M>(f);
    if (m && !addressed_to_us(m->target_system, m->target_component)) m.reset();
    return m;
  }
  /// Sends `msg` on every open channel.
  template <class M>
  void broadcast(const M& msg) {
    for (auto& ch : channels) ch->sender.send(msg, ch->outbox);
  }
  void send_statustexts();
  /// Messages REQUEST_MESSAGE may ask for.
  static bool can_send_on_request(uint32_t msgid) { return telemetry_supported(msgid); }
  void update_truth();

  // command_handler.cpp
  void handle_command(const CommandSource& src, const CommandRequest& cmd);
  uint8_t run_command(const CommandSource& src, const CommandRequest& cmd);
  // param_protocol.cpp
  mavlink::ParamValue param_value(size_t index, bool broadcast_index) const;
  void handle_param_request_list(Channel& ch);
  void handle_param_request_read(Channel& ch, const mavlink::ParamRequestRead& m);
  void handle_param_set(const mavlink::ParamSet& m);
  void apply_stream_param(const std::string& name, double value);
  void pump_param_lists();
  // mission_protocol.cpp
  void handle_mission_frame(Channel& ch, const mavlink::Frame& f);
  void handle_mission_count(Channel& ch, uint8_t sysid, uint8_t compid, const mavlink::MissionCount& m);
  void handle_mission_item(Channel& ch, uint8_t sysid, uint8_t compid, uint16_t seq, uint8_t mission_type,
                           const MissionItem& item);
  void handle_mission_request(Channel& ch, uint8_t sysid, uint8_t compid, uint16_t seq, uint8_t type, bool as_int);
  void send_mission_item(Channel& ch, uint8_t sysid, uint8_t compid, uint16_t seq, bool as_int);
  void send_mission_ack(Channel& ch, uint8_t sysid, uint8_t compid, uint8_t result, uint8_t type);
  void request_next_item(SimTime now);
  void update_mission_upload();
  // rc_input.cpp
  void handle_rc_override(const mavlink::RcChannelsOverride& m);
  void handle_manual_control(const mavlink::ManualControl& m);
  void expire_pilot_input();
  // link_signing.cpp
  /// On a signing channel: checks `f` and counts it; false = drop. Always true elsewhere.
  bool accept_signed(Channel& ch, const mavlink::Frame& f);
  /// Moves this step's frames from ch.outbox to ch.wire, signing them once the channel signs.
  void flush_outbox(Channel& ch);
  // guided_targets.cpp
  uint8_t run_reposition(const CommandRequest& cmd);
  void handle_set_position_target_global(const mavlink::SetPositionTargetGlobalInt& m);
  void handle_set_position_target_local(const mavlink::SetPositionTargetLocalNed& m);

  CopterConfig config;
  Vehicle vehicle;
  Duration loop_period;
  std::vector<std::unique_ptr<Channel>> channels;  // in id order
  int next_channel_id = 0;
  TelemetryCache cache;
  VehicleTruth truth;
  ModeGuided* guided = nullptr;
  ModeAuto* auto_mode = nullptr;
  Upload upload;
  // signing: one replay table and one clock for the whole vehicle, as in the MAVLink C library ArduPilot uses
  std::optional<mavlink::SigningKey> signing_key;
  std::optional<mavlink::SignatureVerifier> verifier;
  uint64_t signing_clock_10us = 0;  // max(simulated time, newest accepted incoming timestamp)
};

}  // namespace skyweave::autopilot
