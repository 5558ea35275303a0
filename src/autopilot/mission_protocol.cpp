#include "mission_protocol.hpp"

#include <cmath>

#include "mode_lookup.hpp"
#include "modes/modes.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

using mavlink::MavCmd;
using mavlink::MavMissionResult;


MissionItem from_wire(uint16_t command, uint8_t frame, float p1, float p2, float p3, float p4, double x, double y,
                      float z, uint8_t autocontinue) {
  MissionItem it;
  it.command = command;
  it.frame = normalise_frame(frame);
  it.param1 = p1;
  it.param2 = p2;
  it.param3 = p3;
  it.param4 = p4;
  it.x = x;
  it.y = y;
  it.z = z;
  it.autocontinue = autocontinue;
  return it;
}

/// MISSION_ITEM_INT carries degE7 for global frames and metres * 1e4 for local ones.
MissionItem from_item_int(const mavlink::MissionItemInt& m) {
  const uint8_t frame = normalise_frame(m.frame);
  const bool global = frame == 0 || frame == 3 || frame == 10;
  const double x = global ? m.x * 1e-7 : m.x * 1e-4;
  const double y = global ? m.y * 1e-7 : m.y * 1e-4;
  return from_wire(m.command, m.frame, m.param1, m.param2, m.param3, m.param4, x, y, m.z, m.autocontinue);
}

}  // namespace

MissionProtocol::MissionProtocol(Vehicle& vehicle, MessageRouter& router, CommandService& commands,
                                 ChannelSet& channels)
    : vehicle_(vehicle), channels_(channels) {
  register_upload(router);
  register_download(router);
  register_current(router, commands);
}

void MissionProtocol::register_upload(MessageRouter& router) {
  router.on_addressed<mavlink::MissionCount>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::MissionCount& m) {
        handle_count(Peer{ch, f.sysid, f.compid}, m);
      });
  router.on_addressed<mavlink::MissionItemInt>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::MissionItemInt& m) {
        handle_item(Peer{ch, f.sysid, f.compid}, m.seq, m.mission_type, from_item_int(m));
      });
  router.on_addressed<mavlink::MissionItem>([this](Channel& ch, const mavlink::Frame& f,
                                                   const mavlink::MissionItem& m) {
    handle_item(Peer{ch, f.sysid, f.compid}, m.seq, m.mission_type,
                from_wire(m.command, m.frame, m.param1, m.param2, m.param3, m.param4, m.x, m.y, m.z, m.autocontinue));
  });
  router.on_addressed<mavlink::MissionClearAll>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::MissionClearAll& m) {
        handle_clear_all(Peer{ch, f.sysid, f.compid}, m);
      });
}

void MissionProtocol::register_download(MessageRouter& router) {
  router.on_addressed<mavlink::MissionRequestList>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::MissionRequestList& m) {
        handle_request_list(Peer{ch, f.sysid, f.compid}, m);
      });
  router.on_addressed<mavlink::MissionRequestInt>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::MissionRequestInt& m) {
        handle_request(Peer{ch, f.sysid, f.compid}, m.seq, m.mission_type, true);
      });
  router.on_addressed<mavlink::MissionRequest>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::MissionRequest& m) {
        handle_request(Peer{ch, f.sysid, f.compid}, m.seq, m.mission_type, false);
      });
}

void MissionProtocol::register_current(MessageRouter& router, CommandService& commands) {
  router.on_addressed<mavlink::MissionSetCurrent>(
      [this](Channel&, const mavlink::Frame&, const mavlink::MissionSetCurrent& m) {
        if (auto* auto_mode = find_mode_as<ModeAuto>(vehicle_, ModeNumber::Auto)) auto_mode->set_current(m.seq);
        vehicle_.note_mission_current_changed();
      });
  commands.add(to_wire(MavCmd::DoSetMissionCurrent), [this](const CommandSource&, const CommandRequest& cmd) {
    auto* auto_mode = find_mode_as<ModeAuto>(vehicle_, ModeNumber::Auto);
    const auto seq = param_as<uint16_t>(cmd.param1);
    const bool ok = auto_mode != nullptr && seq && auto_mode->set_current(*seq);
    return ok ? MavResult::Accepted : MavResult::Failed;
  });
}

void MissionProtocol::send_ack(const Peer& to, uint8_t result, uint8_t type) const {
  mavlink::MissionAck a;
  a.target_system = to.sysid;
  a.target_component = to.compid;
  a.type = result;
  a.mission_type = type;
  to.channel.send(a);
}

void MissionProtocol::request_next_item(SimTime now) {
  Channel* ch = channels_.find(upload_.channel);
  if (ch == nullptr) {
    upload_.active = false;  // the uploading link closed
    return;
  }
  mavlink::MissionRequest r;
  r.target_system = upload_.sysid;
  r.target_component = upload_.compid;
  r.seq = upload_.next;
  r.mission_type = 0;
  ch->send(r);
  upload_.last_request = now;
}

void MissionProtocol::handle_count(const Peer& from, const mavlink::MissionCount& m) {
  if (m.mission_type != 0) return send_ack(from, to_wire(MavMissionResult::Unsupported), m.mission_type);
  if (upload_.active && !upload_.from(from)) return send_ack(from, to_wire(MavMissionResult::Denied), 0);
  if (m.count > Mission::kMaxItems) return send_ack(from, to_wire(MavMissionResult::NoSpace), 0);
  if (m.count == 0) {
    vehicle_.mission().clear();
    upload_.active = false;
    send_ack(from, to_wire(MavMissionResult::Accepted), 0);
    vehicle_.note_mission_current_changed();
    return;
  }
  upload_ = Upload{};
  upload_.active = true;
  upload_.channel = from.channel.id;
  upload_.sysid = from.sysid;
  upload_.compid = from.compid;
  upload_.count = m.count;
  upload_.next = 0;
  upload_.last_rx = vehicle_.now();
  upload_.items.reserve(m.count);
  request_next_item(vehicle_.now());
}

void MissionProtocol::handle_item(const Peer& from, uint16_t seq, uint8_t mission_type, const MissionItem& item) {
  if (mission_type != 0 || !upload_.active) return;
  if (!upload_.from(from)) return send_ack(from, to_wire(MavMissionResult::Denied), 0);
  upload_.last_rx = vehicle_.now();
  if (seq != upload_.next) {
    // a repeat of an item we already have is harmless; anything else is out of order
    if (seq >= upload_.next) send_ack(from, to_wire(MavMissionResult::InvalidSequence), 0);
    return;
  }
  upload_.items.push_back(item);
  ++upload_.next;
  if (upload_.next < upload_.count) return request_next_item(vehicle_.now());
  store_upload(from);
}

void MissionProtocol::store_upload(const Peer& from) {
  // item 0 is home and is not stored from the upload
  Mission& mission = vehicle_.mission();
  mission.clear();
  for (size_t i = 1; i < upload_.items.size(); ++i) mission.items.push_back(upload_.items[i]);
  mission.jump_done.assign(mission.items.size(), 0);
  upload_.active = false;
  send_ack(from, to_wire(MavMissionResult::Accepted), 0);
  vehicle_.note_mission_current_changed();
}

void MissionProtocol::handle_request_list(const Peer& from, const mavlink::MissionRequestList& m) const {
  if (upload_.active && m.mission_type == 0) return send_ack(from, to_wire(MavMissionResult::Denied), 0);
  mavlink::MissionCount c;
  c.target_system = from.sysid;
  c.target_component = from.compid;
  c.count = m.mission_type == 0 ? vehicle_.mission().count() : 0;
  c.mission_type = m.mission_type;
  from.channel.send(c);
}

void MissionProtocol::handle_request(const Peer& from, uint16_t seq, uint8_t type, bool as_int) {
  if (type != 0) return;
  if (seq >= vehicle_.mission().count()) return send_ack(from, to_wire(MavMissionResult::InvalidSequence), 0);
  Link* link = links_.find(from.channel.id);
  if (!as_int && link != nullptr && !link->legacy_hint_sent) {
    link->legacy_hint_sent = true;
    mavlink::Statustext t;
    t.severity = static_cast<uint8_t>(Severity::Warning);
    mavlink::set_string(t.text, "got MISSION_REQUEST; use MISSION_REQUEST_INT!");
    from.channel.send(t);
  }
  send_item(from, seq, as_int);
}

void MissionProtocol::send_item(const Peer& to, uint16_t seq, bool as_int) const {
  const Mission& mission = vehicle_.mission();
  MissionItem it;
  if (seq == 0) {
    const GeoPoint& h = vehicle_.home().geo;
    it = from_wire(mavlink::to_wire(MavCmd::NavWaypoint), 0, 0, 0, 0, 0, h.lat_deg, h.lon_deg,
                   static_cast<float>(h.alt_m), 1);
  } else {
    it = mission.items[seq];
  }
  // MISSION_ITEM_INT and legacy MISSION_ITEM share every field but the coordinates' encoding
  auto fill = [&](auto& m) {
    m.target_system = to.sysid;
    m.target_component = to.compid;
    m.seq = seq;
    m.frame = it.frame;
    m.command = it.command;
    m.current = seq == mission.current ? 1 : 0;
    m.autocontinue = it.autocontinue;
    m.param1 = it.param1;
    m.param2 = it.param2;
    m.param3 = it.param3;
    m.param4 = it.param4;
    m.z = it.z;
    m.mission_type = 0;
  };
  if (as_int) {
    mavlink::MissionItemInt m;
    fill(m);
    m.x = static_cast<int32_t>(std::llround(it.x * 1e7));
    m.y = static_cast<int32_t>(std::llround(it.y * 1e7));
    to.channel.send(m);
  } else {
    mavlink::MissionItem m;
    fill(m);
    m.x = static_cast<float>(it.x);
    m.y = static_cast<float>(it.y);
    to.channel.send(m);
  }
}

void MissionProtocol::handle_clear_all(const Peer& from, const mavlink::MissionClearAll& m) {
  if (m.mission_type != 0) return send_ack(from, to_wire(MavMissionResult::Unsupported), m.mission_type);
  vehicle_.mission().clear();
  upload_.active = false;
  send_ack(from, to_wire(MavMissionResult::Accepted), 0);
  vehicle_.note_mission_current_changed();
}

void MissionProtocol::update_upload() {
  const SimTime now = vehicle_.now();
  if (now - upload_.last_rx >= Duration::ms(8000)) {
    if (Channel* ch = channels_.find(upload_.channel)) {
      send_ack(Peer{*ch, upload_.sysid, upload_.compid}, to_wire(MavMissionResult::OperationCancelled), 0);
    }
    upload_.active = false;
    return;
  }
  if (now - upload_.last_request >= Duration::ms(1000)) request_next_item(now);
}

}  // namespace skyweave::autopilot
