// COMMAND_ACK results per state for the issue-3 commands, and the failsafes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "copter_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

int command_int(Gcs& g, uint16_t cmd, uint8_t frame, float p1, float p2, float p4, int32_t x, int32_t y, float z) {
  mavlink::CommandInt c;
  c.target_system = 1;
  c.target_component = 1;
  c.command = cmd;
  c.frame = frame;
  c.param1 = p1;
  c.param2 = p2;
  c.param4 = p4;
  c.x = x;
  c.y = y;
  c.z = z;
  return g.await_ack(c, cmd);
}

GeoPoint offset(double north, double east) { return LocalFrame(kHome).to_geo(Vec3(north, east, 0)); }
int32_t e7(double deg) { return static_cast<int32_t>(std::llround(deg * 1e7)); }

TEST(Commands, TakeoffOverCommandIntNeedsRelativeFrame) {
  Gcs g;
  g.set_mode(4);
  g.arm();
  EXPECT_EQ(command_int(g, 22, 0, 0, 0, 0, 0, 0, 5.0f), kDenied);
  EXPECT_EQ(command_int(g, 22, 3, 0, 0, 0, 0, 0, 0.0f), kFailed);  // not above the current altitude
  EXPECT_EQ(command_int(g, 22, 3, 0, 0, 0, 0, 0, 5.0f), kAccepted);
  g.run(10.0);
  EXPECT_EQ(g.takeoff(10.0f), kFailed);  // already flying
}

TEST(Commands, RepositionRules) {
  Gcs g;
  g.take_off_guided(5.0f);
  const GeoPoint p = offset(10, 0);
  ASSERT_EQ(g.set_mode(5), kAccepted);  // LOITER
  EXPECT_EQ(command_int(g, 192, 0, -1, 0, NAN, e7(p.lat_deg), e7(p.lon_deg), 590.0f), kDenied);  // not guided
  EXPECT_EQ(command_int(g, 192, 0, -1, 1, NAN, 0, 0, 590.0f), kDenied);                        // bad lat/lon
  EXPECT_EQ(command_int(g, 192, 0, -1, 1, NAN, e7(p.lat_deg), e7(p.lon_deg), 590.0f), kAccepted);  // CHANGE_MODE
  EXPECT_EQ(g.copter.truth().mode_name, "GUIDED");
  g.run(10.0);
  EXPECT_NEAR(g.pos().x(), 10.0, 0.3);
  EXPECT_NEAR(-g.pos().z(), 6.0, 0.3);  // 590 m AMSL = 6 m above home
}

TEST(Commands, ChangeSpeed) {
  Gcs g;
  g.take_off_guided(5.0f);
  EXPECT_EQ(g.command(178, 1, 0), kDenied);
  EXPECT_EQ(g.command(178, 7, 3), kDenied);
  EXPECT_EQ(g.command(178, 1, 3), kAccepted);
  g.go_to_relative(60, 0, 5);
  double vmax = 0;
  for (int i = 0; i < 400 * 15; ++i) {
    g.step();
    vmax = std::max(vmax, g.copter.truth().velocity_ned_m_s.norm());
  }
  EXPECT_LT(vmax, 3.15);
  EXPECT_GT(vmax, 2.8);
  ASSERT_EQ(g.set_mode(5), kAccepted);
  EXPECT_EQ(g.command(178, 1, 3), kFailed);  // LOITER ignores it
}

TEST(Commands, SetHomeAndHomePosition) {
  Gcs g;
  g.keep_frames = true;
  EXPECT_EQ(g.command(410), kAccepted);  // GET_HOME_POSITION
  auto homes = g.received<mavlink::HomePosition>();
  ASSERT_EQ(homes.size(), 1u);
  EXPECT_EQ(homes[0].latitude, e7(kHome.lat_deg));
  EXPECT_TRUE(std::isnan(homes[0].q[0]));
  const GeoPoint p = offset(30, 0);
  EXPECT_EQ(g.command(179, 0, 0, 0, 0, static_cast<float>(p.lat_deg), static_cast<float>(p.lon_deg), 584.0f), kAccepted);
  EXPECT_EQ(g.command(179, 0, 0, 0, 0, 0, 0, 584.0f), kFailed);
  g.frames.clear();
  g.set_mode(4);
  g.arm();  // home moves back to the vehicle on arming, and HOME_POSITION is re-sent
  g.run(0.1);
  homes = g.received<mavlink::HomePosition>();
  ASSERT_FALSE(homes.empty());
  EXPECT_EQ(homes.back().latitude, e7(kHome.lat_deg));
}

TEST(Commands, ConditionYawAndPauseContinue) {
  Gcs g;
  g.take_off_guided(5.0f);
  EXPECT_EQ(g.command(115, 400), kFailed);
  EXPECT_EQ(g.command(115, 90, 0, 1, 0), kAccepted);
  g.run(4.0);
  EXPECT_NEAR(g.copter.truth().yaw_rad, M_PI / 2, 0.05);
  g.go_to_relative(0, 40, 5);
  g.run(3.0);
  EXPECT_EQ(g.command(193, 2), kDenied);
  EXPECT_EQ(g.command(193, 0), kAccepted);  // pause
  g.run(10.0);
  const double paused_at = g.pos().y();
  g.run(2.0);
  EXPECT_NEAR(g.pos().y(), paused_at, 0.1);
  EXPECT_LT(paused_at, 35.0);
  EXPECT_EQ(g.command(193, 1), kAccepted);  // continue
  g.run(15.0);
  EXPECT_NEAR(g.pos().y(), 40.0, 0.3);
  ASSERT_EQ(g.set_mode(2), kAccepted);
  EXPECT_EQ(g.command(193, 0), kFailed);  // ALT_HOLD cannot pause
}

TEST(Commands, RunPrearmChecksAndCapabilitiesAndTimesync) {
  Gcs g;
  g.keep_frames = true;
  EXPECT_EQ(g.command(401), kAccepted);
  EXPECT_EQ(g.command(520, 1), kAccepted);
  auto v = g.received<mavlink::AutopilotVersion>();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(v[0].capabilities & 4);     // MISSION_INT
  EXPECT_TRUE(v[0].capabilities & 8);     // COMMAND_INT
  EXPECT_TRUE(v[0].capabilities & 8192);  // MAVLINK2
  EXPECT_TRUE(v[0].capabilities & 256);   // SET_POSITION_TARGET_GLOBAL_INT
  EXPECT_EQ(v[0].flight_sw_version >> 24, 4u);
  g.set_mode(4);
  g.arm();
  EXPECT_EQ(g.command(401), kTemporarilyRejected);
  mavlink::Timesync ts;
  ts.tc1 = 0;
  ts.ts1 = 12345;
  g.frames.clear();
  g.send(ts);
  g.step();
  auto r = g.received<mavlink::Timesync>();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].ts1, 12345);
  EXPECT_EQ(r[0].tc1, g.now.count_ns());
  // GET_MESSAGE_INTERVAL answers with MESSAGE_INTERVAL
  g.frames.clear();
  EXPECT_EQ(g.command(510, 33), kAccepted);
  auto mi = g.received<mavlink::MessageInterval>();
  ASSERT_EQ(mi.size(), 1u);
  EXPECT_EQ(mi[0].interval_us, 100000);
}

TEST(Failsafe, BatteryLowByCapacityLands) {
  CopterConfig cfg = Gcs::make_config();
  cfg.param_overrides = {{"BATT_CAPACITY", 3300}, {"BATT_LOW_MAH", 3250}, {"BATT_FS_LOW_ACT", 1}};
  Gcs g(cfg);
  g.take_off_guided(10.0f);  // ~18 A: 50 mAh go in about 10 s of hover
  const double t = g.run_until([&] { return g.copter.truth().mode_name == "LAND"; }, 30.0);
  ASSERT_GT(t, 0.0);
  g.run(0.1);
  EXPECT_EQ(g.heartbeat->system_status, 5);  // CRITICAL
  bool found = false;
  for (const auto& s : g.texts) found |= s.rfind("Battery 1 is low", 0) == 0;
  EXPECT_TRUE(found);
  const double landed = g.run_until([&] { return !g.copter.truth().armed; }, 40.0);
  EXPECT_GT(landed, 0.0);
}

/// The GCS failsafe on (FS_GCS_ENABLE 1: RTL), and the ground station's HEARTBEAT that keeps it off.
CopterConfig gcs_failsafe_config() {
  CopterConfig cfg = Gcs::make_config();
  cfg.param_overrides = {{"FS_GCS_ENABLE", 1}};
  return cfg;
}
mavlink::Heartbeat gcs_heartbeat() {
  mavlink::Heartbeat hb;
  hb.type = 6;       // MAV_TYPE_GCS
  hb.autopilot = 8;  // MAV_AUTOPILOT_INVALID
  return hb;
}

TEST(Failsafe, GcsHeartbeatLossRtlAndRecovery) {
  Gcs g(gcs_failsafe_config());
  const mavlink::Heartbeat hb = gcs_heartbeat();
  auto beat = [&] { g.send(hb); };
  beat();
  g.set_mode(4);
  g.arm();
  g.takeoff(5.0f);
  for (int i = 0; i < 12; ++i) {
    beat();
    g.run(1.0);
  }
  g.go_to_relative(20, 0, 5);
  for (int i = 0; i < 10; ++i) {
    beat();
    g.run(1.0);
  }
  // silence: FS_GCS_TIMEOUT 5 s
  const double t = g.run_until([&] { return g.copter.truth().mode_name == "RTL"; }, 10.0);
  ASSERT_GT(t, 4.0);
  EXPECT_LT(t, 6.0);
  EXPECT_TRUE(g.has_text("GCS Failsafe"));
  beat();
  g.run(0.1);
  EXPECT_TRUE(g.has_text("GCS Failsafe Cleared"));
}

// The failsafes are evaluated only when an input changes or a timeout can run out (Vehicle::failsafe_check_due_):
// the loss must still be seen on the first loop past FS_GCS_TIMEOUT, a parameter change in between must move it,
// and a returning HEARTBEAT must clear it on the loop it arrives.
TEST(Failsafe, GcsHeartbeatLossActsOnTheFirstLoopPastTheTimeout) {
  Gcs g(gcs_failsafe_config());
  const mavlink::Heartbeat hb = gcs_heartbeat();
  auto count = [&](const std::string& text) { return std::count(g.texts.begin(), g.texts.end(), text); };
  // steps until `text` is sent, at most `limit_s`; returns the time since `from` (the step that sent it)
  auto time_to_text = [&](const std::string& text, SimTime from, double limit_s) {
    const auto before = count(text);
    while (count(text) == before && (g.now - from).seconds() < limit_s) g.step();
    return g.now - from;
  };
  const Duration loop = g.copter.loop_period();
  g.send(hb);
  g.step();  // the HEARTBEAT is handled at this step's time
  SimTime beat_at = g.now;
  EXPECT_EQ(time_to_text("GCS Failsafe", beat_at, 10.0), Duration::s(5) + loop) << "FS_GCS_TIMEOUT 5 s: silence > 5 s";
  g.send(hb);
  g.step();
  EXPECT_EQ(count("GCS Failsafe Cleared"), 1) << "cleared on the loop the HEARTBEAT arrives";
  beat_at = g.now;
  for (int i = 0; i < 400; ++i) g.step();  // 1 s of silence, then a shorter timeout
  g.set_param("FS_GCS_TIMEOUT", 2.0f);
  EXPECT_EQ(time_to_text("GCS Failsafe", beat_at, 10.0), Duration::s(2) + loop);
  EXPECT_EQ(count("GCS Failsafe"), 2);
}

TEST(Failsafe, FenceCircleBreachReturns) {
  CopterConfig cfg = Gcs::make_config();
  cfg.param_overrides = {{"FENCE_ENABLE", 1}, {"FENCE_RADIUS", 30}};
  Gcs g(cfg);
  g.take_off_guided(5.0f);
  g.go_to_relative(50, 0, 5);
  const double t = g.run_until([&] { return g.copter.truth().mode_name == "RTL"; }, 20.0);
  ASSERT_GT(t, 0.0);
  EXPECT_TRUE(g.has_text("Fence Breach: Circle"));
  EXPECT_LT(g.pos().x(), 33.0);
  const double home = g.run_until([&] { return !g.copter.truth().armed; }, 90.0);
  ASSERT_GT(home, 0.0);
  EXPECT_LT(g.pos().head<2>().norm(), 1.0);
}

TEST(Failsafe, FenceAltitude) {
  CopterConfig cfg = Gcs::make_config();
  cfg.param_overrides = {{"FENCE_ENABLE", 1}, {"FENCE_ALT_MAX", 8}, {"FENCE_ACTION", 2}};
  Gcs g(cfg);
  g.take_off_guided(5.0f);
  g.go_to_relative(0, 0, 12);
  const double t = g.run_until([&] { return g.copter.truth().mode_name == "LAND"; }, 20.0);
  ASSERT_GT(t, 0.0);
  EXPECT_TRUE(g.has_text("Fence Breach: Alt"));
}

}  // namespace
}  // namespace skyweave::autopilot
