// The mission protocol as ArduPilot speaks it (MAVLink "Mission Protocol"; ArduPilot libraries/GCS_MAVLink/
// MissionItemProtocol.cpp, libraries/AP_Mission/AP_Mission.cpp): seq 0 is home; uploads are pulled item by item
// with MISSION_REQUEST (re-requested after 1 s, cancelled after 8 s of silence); downloads answer REQUEST_INT with
// ITEM_INT (and legacy REQUEST with ITEM plus a one-time hint); CLEAR_ALL and SET_CURRENT. Only mission type 0
// (fence and rally lists are not advertised in AUTOPILOT_VERSION).
#include <algorithm>
#include <cmath>

#include "copter_impl.hpp"
#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {

// MAV_MISSION_RESULT
constexpr uint8_t kMissionAccepted = 0;
constexpr uint8_t kMissionUnsupported = 3;
constexpr uint8_t kMissionNoSpace = 4;
constexpr uint8_t kMissionInvalidSequence = 13;
constexpr uint8_t kMissionDenied = 14;
constexpr uint8_t kMissionCancelled = 15;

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

}  // namespace

void Copter::Impl::send_mission_ack(Channel& ch, uint8_t sysid, uint8_t compid, uint8_t result, uint8_t type) {
  mavlink::MissionAck a;
  a.target_system = sysid;
  a.target_component = compid;
  a.type = result;
  a.mission_type = type;
  ch.sender.send(a, ch.outbox);
}

void Copter::Impl::request_next_item(SimTime now) {
  Channel* ch = channel(upload.channel);
  if (ch == nullptr) {
    upload.active = false;
    return;
  }
  mavlink::MissionRequest r;
  r.target_system = upload.sysid;
  r.target_component = upload.compid;
  r.seq = upload.next;
  r.mission_type = 0;
  ch->sender.send(r, ch->outbox);
  upload.last_request = now;
}

void Copter::Impl::handle_mission_count(Channel& ch, uint8_t sysid, uint8_t compid, const mavlink::MissionCount& m) {
  if (m.mission_type != 0) {
    send_mission_ack(ch, sysid, compid, kMissionUnsupported, m.mission_type);
    return;
  }
  if (upload.active && (upload.channel != ch.id || upload.sysid != sysid || upload.compid != compid)) {
    send_mission_ack(ch, sysid, compid, kMissionDenied, 0);
    return;
  }
  if (m.count > Mission::kMaxItems) {
    send_mission_ack(ch, sysid, compid, kMissionNoSpace, 0);
    return;
  }
  if (m.count == 0) {
    vehicle.mission().clear();
    upload.active = false;
    send_mission_ack(ch, sysid, compid, kMissionAccepted, 0);
    vehicle.mission_current_changed = true;
    return;
  }
  upload = Upload{};
  upload.active = true;
  upload.channel = ch.id;
  upload.sysid = sysid;
  upload.compid = compid;
  upload.count = m.count;
  upload.next = 0;
  upload.last_rx = vehicle.now();
  upload.items.reserve(m.count);
  request_next_item(vehicle.now());
}

void Copter::Impl::handle_mission_item(Channel& ch, uint8_t sysid, uint8_t compid, uint16_t seq, uint8_t mission_type,
                                       const MissionItem& item) {
  if (mission_type != 0 || !upload.active) return;
  if (upload.channel != ch.id || upload.sysid != sysid || upload.compid != compid) {
    send_mission_ack(ch, sysid, compid, kMissionDenied, 0);
    return;
  }
  upload.last_rx = vehicle.now();
  if (seq != upload.next) {
    // a repeat of an item we already have is harmless; anything else is out of order
    if (seq >= upload.next) send_mission_ack(ch, sysid, compid, kMissionInvalidSequence, 0);
    return;
  }
  upload.items.push_back(item);
  ++upload.next;
  if (upload.next < upload.count) {
    request_next_item(vehicle.now());
    return;
  }
  // complete: item 0 is home and is not stored from the upload
  Mission& mission = vehicle.mission();
  mission.clear();
  for (size_t i = 1; i < upload.items.size(); ++i) mission.items.push_back(upload.items[i]);
  mission.jump_done.assign(mission.items.size(), 0);
  upload.active = false;
  send_mission_ack(ch, sysid, compid, kMissionAccepted, 0);
  vehicle.mission_current_changed = true;
}

void Copter::Impl::send_mission_item(Channel& ch, uint8_t sysid, uint8_t compid, uint16_t seq, bool as_int) {
  const Mission& mission = vehicle.mission();
  MissionItem it;
  if (seq == 0) {
    const GeoPoint& h = vehicle.home().geo;
    it = from_wire(cmd::kNavWaypoint, 0, 0, 0, 0, 0, h.lat_deg, h.lon_deg, static_cast<float>(h.alt_m), 1);
  } else {
    it = mission.items[seq];
  }
  // MISSION_ITEM_INT and legacy MISSION_ITEM share every field but the coordinates' encoding
  auto fill = [&](auto& m) {
    m.target_system = sysid;
    m.target_component = compid;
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
    ch.sender.send(m, ch.outbox);
  } else {
    mavlink::MissionItem m;
    fill(m);
    m.x = static_cast<float>(it.x);
    m.y = static_cast<float>(it.y);
    ch.sender.send(m, ch.outbox);
  }
}

void Copter::Impl::handle_mission_request(Channel& ch, uint8_t sysid, uint8_t compid, uint16_t seq, uint8_t type,
                                          bool as_int) {
  if (type != 0) return;
  if (seq >= vehicle.mission().count()) {
    send_mission_ack(ch, sysid, compid, kMissionInvalidSequence, 0);
    return;
  }
  if (!as_int && !ch.legacy_request_warned) {
    ch.legacy_request_warned = true;
    mavlink::Statustext t;
    t.severity = static_cast<uint8_t>(Severity::Warning);
    mavlink::set_string(t.text, "got MISSION_REQUEST; use MISSION_REQUEST_INT!");
    ch.sender.send(t, ch.outbox);
  }
  send_mission_item(ch, sysid, compid, seq, as_int);
}

void Copter::Impl::handle_mission_frame(Channel& ch, const mavlink::Frame& f) {
  switch (f.msgid) {
    case mavlink::MissionCount::kId: {
      const auto m = mavlink::decode<mavlink::MissionCount>(f);
      if (addressed_to_us(m->target_system, m->target_component)) handle_mission_count(ch, f.sysid, f.compid, *m);
      return;
    }
    case mavlink::MissionItemInt::kId: {
      const auto m = mavlink::decode<mavlink::MissionItemInt>(f);
      if (!addressed_to_us(m->target_system, m->target_component)) return;
      const bool global = normalise_frame(m->frame) == 0 || normalise_frame(m->frame) == 3 || normalise_frame(m->frame) == 10;
      const double x = global ? m->x * 1e-7 : m->x * 1e-4;
      const double y = global ? m->y * 1e-7 : m->y * 1e-4;
      handle_mission_item(ch, f.sysid, f.compid, m->seq, m->mission_type,
                          from_wire(m->command, m->frame, m->param1, m->param2, m->param3, m->param4, x, y, m->z,
                                    m->autocontinue));
      return;
    }
    case mavlink::MissionItem::kId: {
      const auto m = mavlink::decode<mavlink::MissionItem>(f);
      if (!addressed_to_us(m->target_system, m->target_component)) return;
      handle_mission_item(ch, f.sysid, f.compid, m->seq, m->mission_type,
                          from_wire(m->command, m->frame, m->param1, m->param2, m->param3, m->param4, m->x, m->y, m->z,
                                    m->autocontinue));
      return;
    }
    case mavlink::MissionRequestList::kId: {
      const auto m = mavlink::decode<mavlink::MissionRequestList>(f);
      if (!addressed_to_us(m->target_system, m->target_component)) return;
      if (upload.active && m->mission_type == 0) {
        send_mission_ack(ch, f.sysid, f.compid, kMissionDenied, 0);
        return;
      }
      mavlink::MissionCount c;
      c.target_system = f.sysid;
      c.target_component = f.compid;
      c.count = m->mission_type == 0 ? vehicle.mission().count() : 0;
      c.mission_type = m->mission_type;
      ch.sender.send(c, ch.outbox);
      return;
    }
    case mavlink::MissionRequestInt::kId: {
      const auto m = mavlink::decode<mavlink::MissionRequestInt>(f);
      if (addressed_to_us(m->target_system, m->target_component)) {
        handle_mission_request(ch, f.sysid, f.compid, m->seq, m->mission_type, true);
      }
      return;
    }
    case mavlink::MissionRequest::kId: {
      const auto m = mavlink::decode<mavlink::MissionRequest>(f);
      if (addressed_to_us(m->target_system, m->target_component)) {
        handle_mission_request(ch, f.sysid, f.compid, m->seq, m->mission_type, false);
      }
      return;
    }
    case mavlink::MissionClearAll::kId: {
      const auto m = mavlink::decode<mavlink::MissionClearAll>(f);
      if (!addressed_to_us(m->target_system, m->target_component)) return;
      if (m->mission_type != 0) {
        send_mission_ack(ch, f.sysid, f.compid, kMissionUnsupported, m->mission_type);
        return;
      }
      vehicle.mission().clear();
      upload.active = false;
      send_mission_ack(ch, f.sysid, f.compid, kMissionAccepted, 0);
      vehicle.mission_current_changed = true;
      return;
    }
    case mavlink::MissionSetCurrent::kId: {
      const auto m = mavlink::decode<mavlink::MissionSetCurrent>(f);
      if (!addressed_to_us(m->target_system, m->target_component)) return;
      if (auto_mode != nullptr) auto_mode->set_current(m->seq);
      vehicle.mission_current_changed = true;
      return;
    }
    default:
      return;
  }
}

void Copter::Impl::update_mission_upload() {
  if (!upload.active) return;
  const SimTime now = vehicle.now();
  if (now - upload.last_rx >= Duration::ms(8000)) {
    Channel* ch = channel(upload.channel);
    if (ch != nullptr) send_mission_ack(*ch, upload.sysid, upload.compid, kMissionCancelled, 0);
    upload.active = false;
    return;
  }
  if (now - upload.last_request >= Duration::ms(1000)) request_next_item(now);
}

}  // namespace skyweave::autopilot
