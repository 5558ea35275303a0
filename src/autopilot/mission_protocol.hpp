#pragma once
// The mission protocol as ArduPilot speaks it (ArduPilot MissionItemProtocol.cpp): seq 0 is home; uploads are pulled
// item by item with MISSION_REQUEST (re-requested after 1 s, cancelled after 8 s of silence); downloads answer
// REQUEST_INT with ITEM_INT (and legacy REQUEST with ITEM plus a one-time hint per link); CLEAR_ALL, SET_CURRENT and
// MAV_CMD_DO_SET_MISSION_CURRENT. Only mission type 0 (fence and rally lists are not advertised in
// AUTOPILOT_VERSION).
#include <cstdint>
#include <vector>

#include "channel.hpp"
#include "command_service.hpp"
#include "message_router.hpp"
#include "mission.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::autopilot {

class Vehicle;

class MissionProtocol {
 public:
  MissionProtocol(Vehicle& vehicle, MessageRouter& router, CommandService& commands, ChannelSet& channels);
  MissionProtocol(const MissionProtocol&) = delete;
  MissionProtocol& operator=(const MissionProtocol&) = delete;

  void open(int channel_id) { links_.open(channel_id); }
  void close(int channel_id) { links_.close(channel_id); }
  /// Upload timeouts: re-request the awaited item, or cancel after 8 s of silence (once per step). Inline: most
  /// steps no upload is under way.
  void update() {
    if (upload_.active) update_upload();
  }

 private:
  /// Who a reply goes to: the requesting link and the sender's ids.
  struct Peer {
    Channel& channel;
    uint8_t sysid, compid;
  };
  /// A mission upload in progress (one at a time, from one sender).
  struct Upload {
    bool active = false;
    int channel = -1;
    uint8_t sysid = 0, compid = 0;
    uint16_t count = 0, next = 0;
    SimTime last_rx, last_request;
    std::vector<MissionItem> items;
    bool from(const Peer& p) const { return channel == p.channel.id && sysid == p.sysid && compid == p.compid; }
  };
  struct Link {
    bool legacy_hint_sent = false;  // the one-time MISSION_REQUEST hint
  };

  void register_upload(MessageRouter& router);
  void register_download(MessageRouter& router);
  void register_current(MessageRouter& router, CommandService& commands);
  void send_ack(const Peer& to, uint8_t result, uint8_t type) const;
  void update_upload();
  void request_next_item(SimTime now);
  void handle_count(const Peer& from, const mavlink::MissionCount& m);
  void handle_item(const Peer& from, uint16_t seq, uint8_t mission_type, const MissionItem& item);
  void store_upload(const Peer& from);
  void handle_request_list(const Peer& from, const mavlink::MissionRequestList& m) const;
  void handle_request(const Peer& from, uint16_t seq, uint8_t type, bool as_int);
  void send_item(const Peer& to, uint16_t seq, bool as_int) const;
  void handle_clear_all(const Peer& from, const mavlink::MissionClearAll& m);

  Vehicle& vehicle_;
  ChannelSet& channels_;
  Upload upload_;
  PerChannel<Link> links_;
};

}  // namespace skyweave::autopilot
