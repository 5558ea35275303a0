#pragma once
// Test harness: a ground station that talks to a Copter only through MAVLink frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/autopilot/copter.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::autopilot::testing {

inline const GeoPoint kHome{-35.363261, 149.165230, 584.0};

struct Gcs {
  Copter copter;
  Copter::ChannelId ch;
  mavlink::Sender tx{255, 190};
  mavlink::Parser rx;
  SimTime now;
  std::optional<mavlink::Heartbeat> heartbeat;
  std::optional<mavlink::GlobalPositionInt> position;
  std::optional<mavlink::ExtendedSysState> ess;
  std::vector<mavlink::CommandAck> acks;
  std::vector<std::string> texts;
  std::vector<uint32_t> msgids;  // every message id received, in order
  std::vector<uint8_t> all_bytes;
  std::vector<mavlink::ParamValue> params;
  std::vector<mavlink::Frame> frames;  // every frame received, when keep_frames is set
  bool keep_frames = false;

  explicit Gcs(CopterConfig cfg = make_config()) : copter(cfg), ch(copter.open_channel()) {}
  static CopterConfig make_config() {
    CopterConfig c;
    c.sysid = 1;
    c.home = kHome;
    return c;
  }

  template <class M>
  void send(const M& m) {
    mavlink::FrameBuffer fb;
    tx.send(m, fb);
    copter.receive(ch, fb.bytes());
  }
  void step() {
    now += copter.loop_period();
    copter.step(now);
    mavlink::FrameBuffer& ob = copter.outbox(ch);
    all_bytes.insert(all_bytes.end(), ob.bytes().begin(), ob.bytes().end());
    rx.feed(ob.bytes(), [&](const mavlink::Frame& f) { on_frame(f); });
    ob.clear();
  }
  void on_frame(const mavlink::Frame& f) {
    msgids.push_back(f.msgid);
    if (auto m = mavlink::decode<mavlink::Heartbeat>(f)) heartbeat = *m;
    if (auto m = mavlink::decode<mavlink::GlobalPositionInt>(f)) position = *m;
    if (auto m = mavlink::decode<mavlink::ExtendedSysState>(f)) ess = *m;
    if (auto m = mavlink::decode<mavlink::CommandAck>(f)) acks.push_back(*m);
    if (auto m = mavlink::decode<mavlink::Statustext>(f)) texts.push_back(mavlink::get_string(m->text));
    if (auto m = mavlink::decode<mavlink::ParamValue>(f)) params.push_back(*m);
    if (keep_frames) frames.push_back(f);
  }
  template <class M>
  std::vector<M> received() const {
    std::vector<M> out;
    for (const auto& f : frames) {
      if (auto m = mavlink::decode<M>(f)) out.push_back(*m);
    }
    return out;
  }
  void set_param(const std::string& name, float value) {
    mavlink::ParamSet ps;
    ps.target_system = 1;
    ps.target_component = 1;
    mavlink::set_string(ps.param_id, name);
    ps.param_value = value;
    ps.param_type = 9;
    send(ps);
    step();
  }
  void rc(uint16_t roll, uint16_t pitch, uint16_t throttle, uint16_t yaw) {
    mavlink::RcChannelsOverride o;
    o.target_system = 1;
    o.target_component = 1;
    o.chan1_raw = roll;
    o.chan2_raw = pitch;
    o.chan3_raw = throttle;
    o.chan4_raw = yaw;
    send(o);
  }
  void take_off_guided(float alt) {
    EXPECT_EQ(set_mode(4), 0);
    EXPECT_EQ(arm(), 0);
    EXPECT_EQ(takeoff(alt), 0);
    run(12.0);
  }
  Vec3 pos() const { return copter.truth().position_ned_m; }

  /// A mission item in GLOBAL_RELATIVE_ALT at (north, east) metres from home.
  mavlink::MissionItemInt item(uint16_t seq, uint16_t command, double north_m, double east_m, float alt_m,
                               float p1 = 0, float p2 = 0, float p3 = 0) const {
    LocalFrame f(kHome);
    const GeoPoint gp = f.to_geo(Vec3(north_m, east_m, 0.0));
    mavlink::MissionItemInt m;
    m.target_system = 1;
    m.target_component = 1;
    m.seq = seq;
    m.frame = 6;
    m.command = command;
    m.autocontinue = 1;
    m.param1 = p1;
    m.param2 = p2;
    m.param3 = p3;
    m.x = (north_m == 0.0 && east_m == 0.0 && command != 16) ? 0 : static_cast<int32_t>(std::llround(gp.lat_deg * 1e7));
    m.y = (north_m == 0.0 && east_m == 0.0 && command != 16) ? 0 : static_cast<int32_t>(std::llround(gp.lon_deg * 1e7));
    m.z = alt_m;
    return m;
  }
  /// Uploads items (seq 0 = home placeholder is added) answering each MISSION_REQUEST; returns the MISSION_ACK type.
  int upload(std::vector<mavlink::MissionItemInt> items) {
    mavlink::MissionItemInt home = item(0, 16, 0, 0, 0);
    items.insert(items.begin(), home);
    for (uint16_t i = 0; i < items.size(); ++i) items[i].seq = i;
    const bool keep = keep_frames;
    keep_frames = true;
    frames.clear();
    mavlink::MissionCount c;
    c.target_system = 1;
    c.target_component = 1;
    c.count = static_cast<uint16_t>(items.size());
    send(c);
    size_t handled = 0;
    for (int i = 0; i < 4000; ++i) {
      step();
      for (; handled < frames.size(); ++handled) {
        const auto& fr = frames[handled];
        if (auto r = mavlink::decode<mavlink::MissionRequest>(fr)) send(items.at(r->seq));
        if (auto a = mavlink::decode<mavlink::MissionAck>(fr)) {
          keep_frames = keep;
          return a->type;
        }
      }
    }
    keep_frames = keep;
    return -1;
  }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / copter.loop_period().seconds()));
    for (int i = 0; i < n; ++i) step();
  }
  /// Steps until pred() holds; returns the simulated seconds it took, or -1 after max_s.
  double run_until(const std::function<bool()>& pred, double max_s) {
    const SimTime start = now;
    while ((now - start).seconds() < max_s) {
      step();
      if (pred()) return (now - start).seconds();
    }
    return -1.0;
  }
  /// Sends COMMAND_LONG and returns the result of its COMMAND_ACK (-1 if none within 0.1 s).
  int command(uint16_t cmd, float p1 = 0, float p2 = 0, float p3 = 0, float p4 = 0, float p5 = 0, float p6 = 0,
              float p7 = 0) {
    mavlink::CommandLong c;
    c.target_system = 1;
    c.target_component = 1;
    c.command = cmd;
    c.param1 = p1; c.param2 = p2; c.param3 = p3; c.param4 = p4; c.param5 = p5; c.param6 = p6; c.param7 = p7;
    return await_ack(c, cmd);
  }
  template <class M>
  int await_ack(const M& m, uint16_t cmd) {
    acks.clear();
    send(m);
    for (int i = 0; i < 40; ++i) {
      step();
      for (const auto& a : acks) {
        if (a.command == cmd) {
          EXPECT_EQ(acks.size(), 1u) << "exactly one ACK per command";
          EXPECT_EQ(a.target_system, 255);
          EXPECT_EQ(a.target_component, 190);
          return a.result;
        }
      }
    }
    return -1;
  }
  int set_mode(uint32_t mode) { return command(176, 1.0f, static_cast<float>(mode)); }
  int arm() { return command(400, 1.0f); }
  int takeoff(float alt) { return command(22, 0, 0, 0, 0, 0, 0, alt); }
  double rel_alt() const { return position ? position->relative_alt / 1000.0 : 0.0; }
  bool has_text(const std::string& t) const {
    for (const auto& s : texts) {
      if (s == t) return true;
    }
    return false;
  }
  void go_to_relative(double north_m, double east_m, float alt_rel_m) {
    LocalFrame f(kHome);
    const GeoPoint g = f.to_geo(Vec3(north_m, east_m, 0.0));
    mavlink::SetPositionTargetGlobalInt t;
    t.target_system = 1;
    t.target_component = 1;
    t.coordinate_frame = 6;  // GLOBAL_RELATIVE_ALT_INT
    t.type_mask = 0x0FF8;    // position only
    t.lat_int = static_cast<int32_t>(std::llround(g.lat_deg * 1e7));
    t.lon_int = static_cast<int32_t>(std::llround(g.lon_deg * 1e7));
    t.alt = alt_rel_m;
    send(t);
  }
};

inline constexpr int kAccepted = 0, kTemporarilyRejected = 1, kDenied = 2, kUnsupported = 3, kFailed = 4;


}  // namespace skyweave::autopilot::testing
