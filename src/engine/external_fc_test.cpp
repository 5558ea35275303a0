// External flight controllers on the engine side: the telemetry that gives the engine a position, mode and armed
// state, the byte hand-over with the io layer, and a whole run whose MAV 2 flies through an external controller
// (here a built-in Copter the test steps itself, the bytes passed by a LiveLink as the io layer would).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/engine/external_fc.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::engine {
namespace {

const GeoPoint kStart{43.0, -78.0, 180.0};
constexpr uint8_t kSysid = 2;

template <class M>
mavlink::Frame frame_of(const M& m, uint8_t sysid = kSysid, uint8_t compid = 1) {
  const auto bytes = mavlink::encode(m, mavlink::Header{sysid, compid, 0});
  auto f = mavlink::parse_frame(bytes);
  EXPECT_TRUE(f.has_value());
  return *f;
}

mavlink::Heartbeat heartbeat(bool armed, mavlink::CopterMode mode) {
  mavlink::Heartbeat h;
  h.type = mavlink::to_wire(mavlink::MavType::Quadrotor);
  h.autopilot = mavlink::to_wire(mavlink::MavAutopilot::Ardupilotmega);
  h.base_mode = armed ? mavlink::to_wire(mavlink::MavModeFlag::SafetyArmed) : 0;
  h.custom_mode = static_cast<uint32_t>(mode);
  return h;
}

mavlink::GlobalPositionInt position_at(const GeoPoint& p, double rel_alt_m) {
  mavlink::GlobalPositionInt g;
  g.lat = static_cast<int32_t>(std::lround(p.lat_deg * 1e7));
  g.lon = static_cast<int32_t>(std::lround(p.lon_deg * 1e7));
  g.alt = static_cast<int32_t>(std::lround(p.alt_m * 1e3));
  g.relative_alt = static_cast<int32_t>(std::lround(rel_alt_m * 1e3));
  g.vx = 150;  // cm/s north
  g.vy = -20;
  g.vz = 10;
  g.hdg = 9000;
  return g;
}

std::vector<std::string> kinds(const std::vector<autopilot::FlightEvent>& events) {
  std::vector<std::string> out;
  for (const auto& e : events) out.push_back(e.kind + (e.detail.empty() ? "" : " " + e.detail));
  return out;
}

TEST(ExternalFcTelemetry, PositionComesFromGlobalPositionIntRelativeToTheStart) {
  ExternalFcTelemetry t(kSysid, kStart);
  std::vector<autopilot::FlightEvent> ev;
  EXPECT_FALSE(t.has_position());
  // zeros: ArduPilot's "no EKF origin yet" must not put the vehicle at 0N 0E
  t.on_frame(frame_of(position_at({0.0, 0.0, 0.0}, 0.0)), SimTime(), ev);
  EXPECT_FALSE(t.has_position());

  const GeoPoint p = LocalFrame(kStart).to_geo(Vec3(12.0, -5.0, -7.0));  // 12 m N, 5 m W, 7 m up
  t.on_frame(frame_of(position_at(p, 7.0)), SimTime() + Duration::ms(100), ev);
  ASSERT_TRUE(t.has_position());
  EXPECT_NEAR(t.state().position_ned_m.x(), 12.0, 0.02);
  EXPECT_NEAR(t.state().position_ned_m.y(), -5.0, 0.02);
  EXPECT_NEAR(t.state().position_ned_m.z(), -7.0, 0.002);
  EXPECT_NEAR(t.state().velocity_ned_m_s.x(), 1.5, 1e-9);
  EXPECT_NEAR(t.state().velocity_ned_m_s.y(), -0.2, 1e-9);
  EXPECT_NEAR(t.position()->lat_deg, p.lat_deg, 1e-7);

  mavlink::Attitude a;
  a.roll = 0.1f;
  a.pitch = -0.2f;
  a.yaw = 1.0f;
  t.on_frame(frame_of(a), SimTime(), ev);
  EXPECT_FLOAT_EQ(static_cast<float>(t.state().roll_rad), 0.1f);
  EXPECT_FLOAT_EQ(static_cast<float>(t.state().pitch_rad), -0.2f);
  EXPECT_FLOAT_EQ(static_cast<float>(t.state().yaw_rad), 1.0f);
  EXPECT_TRUE(ev.empty());
}

TEST(ExternalFcTelemetry, OnlyTheExpectedAutopilotCountsAndAWrongSystemIdIsReportedOnce) {
  ExternalFcTelemetry t(kSysid, kStart);
  std::vector<autopilot::FlightEvent> ev;
  const GeoPoint p = LocalFrame(kStart).to_geo(Vec3(30.0, 0.0, 0.0));
  t.on_frame(frame_of(position_at(p, 0.0), 1), SimTime(), ev);       // another vehicle
  t.on_frame(frame_of(position_at(p, 0.0), kSysid, 191), SimTime(), ev);  // a companion computer on the vehicle
  EXPECT_FALSE(t.has_position());
  mavlink::Heartbeat gcs = heartbeat(true, mavlink::CopterMode::Guided);
  gcs.type = mavlink::to_wire(mavlink::MavType::Gcs);
  gcs.autopilot = mavlink::to_wire(mavlink::MavAutopilot::Invalid);
  t.on_frame(frame_of(gcs, 255, 1), SimTime(), ev);
  t.on_frame(frame_of(gcs, kSysid, 1), SimTime(), ev);  // not an autopilot: no armed state from it
  EXPECT_FALSE(t.state().armed);
  EXPECT_TRUE(ev.empty());
  t.on_frame(frame_of(heartbeat(false, mavlink::CopterMode::Stabilize), 1), SimTime() + Duration::s(1), ev);
  t.on_frame(frame_of(heartbeat(false, mavlink::CopterMode::Stabilize), 1), SimTime() + Duration::s(2), ev);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, "FC_SYSID");
  EXPECT_EQ(ev[0].detail, "flight controller is system 1, the agent targets 2 (set its SYSID_THISMAV to 2)");
  EXPECT_EQ(ev[0].time, SimTime() + Duration::s(1));
}

TEST(ExternalFcTelemetry, HeartbeatsGiveModeArmAndDisarmEventsLandedStateGivesTakeoffAndLand) {
  ExternalFcTelemetry t(kSysid, kStart);
  std::vector<autopilot::FlightEvent> ev;
  SimTime now;
  auto at = [&](auto msg) {
    now = now + Duration::ms(100);
    t.on_frame(frame_of(msg), now, ev);
  };
  at(heartbeat(false, mavlink::CopterMode::Stabilize));  // the first only tells the mode
  EXPECT_EQ(t.state().mode_name, "STABILIZE");
  at(heartbeat(false, mavlink::CopterMode::Guided));
  at(heartbeat(true, mavlink::CopterMode::Guided));
  mavlink::ExtendedSysState s;
  s.landed_state = mavlink::to_wire(mavlink::MavLandedState::OnGround);
  at(s);
  s.landed_state = mavlink::to_wire(mavlink::MavLandedState::Takeoff);
  at(s);
  EXPECT_TRUE(t.state().airborne);
  at(heartbeat(true, mavlink::CopterMode::Land));
  s.landed_state = mavlink::to_wire(mavlink::MavLandedState::OnGround);
  at(s);
  at(heartbeat(false, mavlink::CopterMode::Land));
  EXPECT_EQ(kinds(ev), (std::vector<std::string>{"MODE GUIDED", "ARM GUIDED", "TAKEOFF GUIDED", "MODE LAND", "LAND LAND",
                                                 "DISARM reported by the flight controller"}));
  EXPECT_EQ(ev[1].time, SimTime() + Duration::ms(300));
  EXPECT_FALSE(t.state().armed);
}

TEST(ExternalFcTelemetry, WithoutLandedStateAirborneIsArmedAndAboveHome) {
  ExternalFcTelemetry t(kSysid, kStart);
  std::vector<autopilot::FlightEvent> ev;
  t.on_frame(frame_of(heartbeat(true, mavlink::CopterMode::Guided)), SimTime(), ev);
  t.on_frame(frame_of(position_at(kStart, 0.2)), SimTime(), ev);
  EXPECT_FALSE(t.state().airborne);
  t.on_frame(frame_of(position_at(kStart, 2.0)), SimTime(), ev);
  EXPECT_TRUE(t.state().airborne);
  EXPECT_EQ(kinds(ev), (std::vector<std::string>{"ARM GUIDED", "TAKEOFF GUIDED"}));
}

TEST(ExternalFlightController, CarriesBytesOnlyWhileLinkedAndAsksForStreamsOnEachConnection) {
  ExternalFlightController fc(2, kSysid, "tcp:127.0.0.1:5770", kStart);
  std::vector<uint8_t> out;
  mavlink::FrameBuffer own;
  fc.add_own_frames(own);
  EXPECT_TRUE(own.empty());
  const std::vector<uint8_t> agent_bytes{1, 2, 3};
  fc.from_agent(agent_bytes);  // nobody there: dropped, not queued for a later connection
  fc.take_bytes_to_fc(out);
  EXPECT_TRUE(out.empty());

  fc.on_link_up(SimTime() + Duration::s(1), "connected to tcp:127.0.0.1:5770");
  EXPECT_TRUE(fc.link_up());
  fc.add_own_frames(own);
  ASSERT_EQ(own.frame_count(), 5u);
  std::vector<uint8_t> streams;
  own.for_each_frame([&](std::span<const uint8_t> f) {
    const auto parsed = mavlink::parse_frame(f);
    ASSERT_TRUE(parsed);
    const auto r = mavlink::decode<mavlink::RequestDataStream>(*parsed);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->target_system, kSysid);
    EXPECT_EQ(r->start_stop, 1);
    streams.push_back(r->req_stream_id);
  });
  EXPECT_EQ(streams, (std::vector<uint8_t>{6, 10, 2, 1, 12}));  // POSITION, EXTRA1, EXTENDED_STATUS, RAW_SENSORS, EXTRA3
  own.clear();
  fc.add_own_frames(own);
  EXPECT_TRUE(own.empty());  // once per connection
  fc.from_agent(agent_bytes);
  fc.take_bytes_to_fc(out);
  EXPECT_EQ(out, agent_bytes);
  out.clear();
  fc.take_bytes_to_fc(out);
  EXPECT_TRUE(out.empty());

  // a frame split across two reads reaches the agent whole; a half frame cut by a lost link is discarded
  const auto hb = mavlink::encode(heartbeat(false, mavlink::CopterMode::Stabilize), mavlink::Header{kSysid, 1, 0});
  fc.on_bytes_from_fc(std::span<const uint8_t>(hb).first(5), SimTime());
  fc.on_link_lost(SimTime() + Duration::s(2), "lost: connection reset by peer");
  EXPECT_FALSE(fc.link_up());
  fc.on_link_up(SimTime() + Duration::s(3), "connected to tcp:127.0.0.1:5770");
  fc.on_bytes_from_fc(std::span<const uint8_t>(hb).subspan(5), SimTime());
  EXPECT_EQ(fc.to_agent().frame_count(), 0u);
  fc.on_bytes_from_fc(std::span<const uint8_t>(hb).first(7), SimTime());
  fc.on_bytes_from_fc(std::span<const uint8_t>(hb).subspan(7), SimTime());
  ASSERT_EQ(fc.to_agent().frame_count(), 1u);
  EXPECT_EQ(std::vector<uint8_t>(fc.to_agent().bytes().begin(), fc.to_agent().bytes().end()), hb);
  EXPECT_EQ(kinds(fc.events()),
            (std::vector<std::string>{"FC_LINK connected to tcp:127.0.0.1:5770", "FC_LINK lost: connection reset by peer",
                                      "FC_LINK connected to tcp:127.0.0.1:5770"}));
}

/// Plays the io layer for one external controller: a Copter stepped on the simulation's ticks, its agent-channel bytes
/// passed both ways once per tick. Loses the link for a while when asked.
class LoopbackFc final : public LiveLink {
 public:
  LoopbackFc(ExternalFlightController& ext, const GeoPoint& home) : ext_(ext), copter_(config(home)) {
    channel_ = copter_.open_channel();
  }
  void exchange(SimTime now) override {
    const bool down = now >= outage_from_ && now < outage_until_;
    if (down && ext_.link_up()) ext_.on_link_lost(now, "lost: test outage");
    if (!down && !ext_.link_up()) ext_.on_link_up(now, "connected to loopback");
    std::vector<uint8_t> to_fc;
    ext_.take_bytes_to_fc(to_fc);
    copter_.receive(channel_, to_fc);
    copter_.step(now);
    auto& out = copter_.outbox(channel_);
    if (!down) ext_.on_bytes_from_fc(out.bytes(), now);
    out.clear();
  }
  const autopilot::Copter& copter() const { return copter_; }
  SimTime outage_from_ = SimTime::max();
  SimTime outage_until_ = SimTime::max();

 private:
  static autopilot::CopterConfig config(const GeoPoint& home) {
    autopilot::CopterConfig c;
    c.sysid = kSysid;
    c.home = home;
    c.loop_rate_hz = 100;
    return c;
  }
  ExternalFlightController& ext_;
  autopilot::Copter copter_;
  autopilot::Copter::ChannelId channel_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> mav_events(const std::string& events_csv, const std::string& mav) {
  std::vector<std::string> out;
  std::istringstream is(events_csv);
  for (std::string line; std::getline(is, line);) {
    std::istringstream ls(line);
    std::string t, m, kind;
    std::getline(ls, t, ',');
    std::getline(ls, m, ',');
    std::getline(ls, kind, ',');
    const bool flight_event = !kind.empty() && std::all_of(kind.begin(), kind.end(), [](char c) { return std::isupper(c) || c == '_'; });
    if (m == mav && flight_event) out.push_back(kind);  // not the mission's own log lines
  }
  return out;
}

class ExternalFcRun : public ::testing::Test {
 protected:
  void SetUp() override {
    agent::register_builtin_missions(missions_);
    net::register_builtin_network_models(networks_);
    out_dir_ = ::testing::TempDir() + "/sw-extfc-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(out_dir_);
  }
  ScenarioConfig scenario() const {
    return parse_scenario(R"(name: ext
duration_s: 120
loop_rate_hz: 100
home: {lat_deg: 43.0, lon_deg: -78.0, alt_m: 180}
vehicles:
  - id: 1
    mission: takeoff-loiter-land
    params: {altitude_m: 3, east_m: 0, loiter_s: 3, notify: 2}
  - id: 2
    north_m: 9
    fc: {connect: tcp:127.0.0.1:1}
    mission: takeoff-loiter-land
    params: {altitude_m: 3, east_m: 0, loiter_s: 1, wait_for_message: true, notify: 0}
)", "ext.yaml");
  }
  /// MAV 2's start: 9 m north of home, on the ground
  GeoPoint start_of_2() const {
    const ScenarioConfig sc = scenario();
    GeoPoint p = LocalFrame(sc.home).to_geo(Vec3(9.0, 0.0, 0.0));
    p.alt_m = sc.home.alt_m;
    return p;
  }
  agent::MissionRegistry missions_;
  net::NetworkRegistry networks_;
  std::string out_dir_;
};

TEST_F(ExternalFcRun, TheMissionFliesThroughTheExternalControllerAndItsTelemetryPlacesTheVehicle) {
  const ScenarioConfig sc = scenario();
  RunOptions o;
  o.out_dir = out_dir_;
  Simulation sim(sc, missions_, networks_, o);
  EXPECT_EQ(sim.builtin_vehicle_ids(), (std::vector<MavId>{1}));
  ASSERT_EQ(sim.external_flight_controllers().size(), 1u);
  ExternalFlightController& ext = *sim.external_flight_controllers()[0];
  EXPECT_EQ(ext.id(), 2);
  EXPECT_EQ(ext.endpoint(), "tcp:127.0.0.1:1");
  const GeoPoint start2 = start_of_2();
  LoopbackFc fc(ext, start2);
  sim.add_live_link(&fc);
  double max_alt_m = 0;
  while (sim.step()) max_alt_m = std::max(max_alt_m, -fc.copter().truth().position_ned_m.z());
  sim.finish(0.0);

  EXPECT_GT(max_alt_m, 2.5);
  EXPECT_FALSE(fc.copter().truth().armed);
  const std::string events = slurp(out_dir_ + "/events.csv");
  EXPECT_EQ(mav_events(events, "2"),
            (std::vector<std::string>{"FC_LINK", "MODE", "ARM", "TAKEOFF", "MODE", "LAND", "DISARM", "MISSION_END"}))
      << events;
  const std::string summary = slurp(out_dir_ + "/summary.json");
  EXPECT_NE(summary.find("\"all_missions_finished\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"flight_controller\": \"tcp:127.0.0.1:1\""), std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"flight_controller\""), summary.rfind("\"flight_controller\""));  // MAV 1 has none
  // the agent's link in the tlog: the controller's heartbeats and the engine's stream requests among the frames
  std::ifstream tlog(out_dir_ + "/mav-2.tlog", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(tlog)), std::istreambuf_iterator<char>());
  EXPECT_GT(bytes.size(), 10000u);

  // telemetry.csv: MAV 2's rows follow the external controller's own reports, at its true position
  std::istringstream rows(slurp(out_dir_ + "/telemetry.csv"));
  std::string line;
  std::getline(rows, line);
  size_t rows_2 = 0;
  double max_rel_alt_2 = 0;
  while (std::getline(rows, line)) {
    std::istringstream ls(line);
    std::vector<std::string> f;
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    if (f[1] != "2") continue;
    ++rows_2;
    EXPECT_NEAR(std::stod(f[2]), start2.lat_deg, 1e-5);  // east_m 0: it stays over its start
    max_rel_alt_2 = std::max(max_rel_alt_2, std::stod(f[5]));
  }
  EXPECT_GT(rows_2, 100u);
  EXPECT_NEAR(max_rel_alt_2, max_alt_m, 0.3);
}

TEST_F(ExternalFcRun, ALostLinkIsLoggedAndTheRunResumesAfterReconnection) {
  RunOptions o;
  o.out_dir = out_dir_;
  o.write_tlogs = false;
  Simulation sim(scenario(), missions_, networks_, o);
  LoopbackFc fc(*sim.external_flight_controllers()[0], start_of_2());
  fc.outage_from_ = SimTime() + Duration::s(2);
  fc.outage_until_ = SimTime() + Duration::s(4);
  sim.add_live_link(&fc);
  while (sim.step()) {
  }
  sim.finish(0.0);
  const std::string events = slurp(out_dir_ + "/events.csv");
  EXPECT_NE(events.find("2.0000,2,FC_LINK,lost: test outage"), std::string::npos) << events;
  EXPECT_NE(events.find("4.0000,2,FC_LINK,connected to loopback"), std::string::npos) << events;
  EXPECT_NE(slurp(out_dir_ + "/summary.json").find("\"all_missions_finished\": true"), std::string::npos);
}

}  // namespace
}  // namespace skyweave::engine
