// Mission protocol and AUTO over MAVLink.
#include <gtest/gtest.h>

#include <cmath>

#include "copter_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kWp = 16, kLand = 21, kTakeoff = 22, kRtl = 20, kLoiterTime = 19, kJump = 177, kSpeed = 178;

TEST(Mission, UploadDownloadClear) {
  Gcs g;
  ASSERT_EQ(g.upload({g.item(1, kTakeoff, 0, 0, 10), g.item(2, kWp, 20, 0, 10, 2.0f), g.item(3, kLand, 0, 0, 0)}), 0);
  // download: count includes home, items come back as requested
  g.keep_frames = true;
  g.frames.clear();
  mavlink::MissionRequestList rl;
  rl.target_system = 1;
  rl.target_component = 1;
  g.send(rl);
  g.run(0.05);
  auto counts = g.received<mavlink::MissionCount>();
  ASSERT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts[0].count, 4);
  for (uint16_t seq = 0; seq < 4; ++seq) {
    mavlink::MissionRequestInt r;
    r.target_system = 1;
    r.target_component = 1;
    r.seq = seq;
    g.send(r);
  }
  g.run(0.05);
  auto items = g.received<mavlink::MissionItemInt>();
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0].command, kWp);  // home
  EXPECT_NEAR(items[0].z, kHome.alt_m, 0.01);
  EXPECT_EQ(items[1].command, kTakeoff);
  EXPECT_EQ(items[1].frame, 3);  // stored as GLOBAL_RELATIVE_ALT
  EXPECT_FLOAT_EQ(items[2].param1, 2.0f);
  EXPECT_EQ(items[2].x, g.item(2, kWp, 20, 0, 10).x);
  // legacy MISSION_REQUEST gets MISSION_ITEM and a one-time hint
  mavlink::MissionRequest legacy;
  legacy.target_system = 1;
  legacy.target_component = 1;
  legacy.seq = 2;
  g.send(legacy);
  g.send(legacy);
  g.run(0.05);
  EXPECT_EQ(g.received<mavlink::MissionItem>().size(), 2u);
  EXPECT_EQ(std::count(g.texts.begin(), g.texts.end(), std::string("got MISSION_REQUEST; use MISSION_REQUEST_INT!")), 1);
  // clear
  mavlink::MissionClearAll ca;
  ca.target_system = 1;
  ca.target_component = 1;
  g.frames.clear();
  g.send(ca);
  g.run(0.05);
  ASSERT_EQ(g.received<mavlink::MissionAck>().size(), 1u);
  g.frames.clear();
  g.send(rl);
  g.run(0.05);
  EXPECT_EQ(g.received<mavlink::MissionCount>().at(0).count, 1);
}

TEST(Mission, UploadRerequestsAndTimesOut) {
  Gcs g;
  g.keep_frames = true;
  mavlink::MissionCount c;
  c.target_system = 1;
  c.target_component = 1;
  c.count = 3;
  g.send(c);
  g.run(3.05);
  // MISSION_REQUEST(0) at once and again every second
  auto reqs = g.received<mavlink::MissionRequest>();
  ASSERT_EQ(reqs.size(), 4u);
  for (const auto& r : reqs) EXPECT_EQ(r.seq, 0);
  // a wrong sequence number is refused
  g.send(g.item(2, kWp, 0, 0, 10));
  g.run(0.05);
  auto acks = g.received<mavlink::MissionAck>();
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, 13);  // INVALID_SEQUENCE
  g.frames.clear();
  g.run(8.0);
  acks = g.received<mavlink::MissionAck>();
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, 15);  // OPERATION_CANCELLED after 8 s
  // too many
  c.count = 2000;
  g.frames.clear();
  g.send(c);
  g.run(0.05);
  EXPECT_EQ(g.received<mavlink::MissionAck>().at(0).type, 4);  // NO_SPACE
}

TEST(Mission, AutoFromTheGroundReachesEveryWaypointAndDisarms) {
  Gcs g;
  ASSERT_EQ(g.upload({g.item(1, kTakeoff, 0, 0, 10), g.item(2, kWp, 20, 0, 10), g.item(3, kWp, 20, 20, 10),
                      g.item(4, kSpeed, 0, 0, 0, 1.0f, 3.0f), g.item(5, kWp, 0, 20, 10, 2.0f),
                      g.item(6, kLand, 0, 0, 0)}),
            0);
  // AUTO is refused while armed on the ground without a mission... here it has one: GUIDED, arm, MISSION_START
  ASSERT_EQ(g.set_mode(4), kAccepted);
  ASSERT_EQ(g.arm(), kAccepted);
  EXPECT_EQ(g.command(300, 1.0f), kDenied);
  ASSERT_EQ(g.command(300), kAccepted);
  EXPECT_EQ(g.copter.truth().mode_name, "AUTO");
  g.keep_frames = true;
  g.frames.clear();
  double max_speed = 0;
  std::optional<SimTime> speed_changed_at;
  const double t = g.run_until([&] {
    const double v = g.copter.truth().velocity_ned_m_s.head<2>().norm();
    // once the vehicle has had 3 s to slow from the previous leg
    if (speed_changed_at && (g.now - *speed_changed_at).seconds() > 3.0) max_speed = std::max(max_speed, v);
    if (!speed_changed_at) {
      for (const auto& r : g.received<mavlink::MissionItemReached>()) {
        if (r.seq >= 3) speed_changed_at = g.now;
      }
    }
    return !g.copter.truth().armed;
  }, 200.0);
  ASSERT_GT(t, 0.0);
  std::vector<uint16_t> reached;
  for (const auto& r : g.received<mavlink::MissionItemReached>()) reached.push_back(r.seq);
  const std::vector<uint16_t> expected{1, 2, 3, 5, 6};
  EXPECT_EQ(reached, expected);
  EXPECT_LE(max_speed, 3.15);
  EXPECT_GT(max_speed, 2.5);  // DO_CHANGE_SPEED 3 m/s for the last leg
  EXPECT_TRUE(g.has_text("Mission: 1 Takeoff"));
  EXPECT_TRUE(g.has_text("Reached command #2"));
  // landed where item 6 said: the current position (above item 5)
  EXPECT_NEAR(g.pos().y(), 20.0, 1.0);
  EXPECT_NEAR(g.pos().x(), 0.0, 1.0);
  const auto cur = g.received<mavlink::MissionCurrent>();
  ASSERT_FALSE(cur.empty());
  EXPECT_EQ(cur.back().total, 6);
}

TEST(Mission, AutoRefusedArmedOnGroundWithoutTakeoff) {
  Gcs g;
  ASSERT_EQ(g.upload({g.item(1, kWp, 20, 0, 10)}), 0);
  ASSERT_EQ(g.set_mode(4), kAccepted);
  ASSERT_EQ(g.arm(), kAccepted);
  EXPECT_EQ(g.set_mode(3), kFailed);
  EXPECT_TRUE(g.has_text("Auto: Missing Takeoff Cmd"));
  EXPECT_EQ(g.command(300), kFailed);
  // disarmed, AUTO can be selected, but not armed into
  Gcs h;
  EXPECT_EQ(h.set_mode(3), kAccepted);
  EXPECT_EQ(h.arm(), kFailed);
}

TEST(Mission, JumpLoiterTimeAndRtlItem) {
  Gcs g;
  ASSERT_EQ(g.upload({g.item(1, kTakeoff, 0, 0, 5), g.item(2, kWp, 10, 0, 5), g.item(3, kWp, 0, 0, 5),
                      g.item(4, kJump, 0, 0, 0, 2.0f, 1.0f), g.item(5, kLoiterTime, 0, 10, 5, 3.0f),
                      g.item(6, kRtl, 0, 0, 0)}),
            0);
  g.set_mode(4);
  g.arm();
  ASSERT_EQ(g.command(300), kAccepted);
  g.keep_frames = true;
  g.frames.clear();
  const double t = g.run_until([&] { return !g.copter.truth().armed; }, 300.0);
  ASSERT_GT(t, 0.0);
  std::vector<uint16_t> reached;
  for (const auto& r : g.received<mavlink::MissionItemReached>()) reached.push_back(r.seq);
  // 2, 3, then jump back once: 2, 3 again, then loiter 5, RTL 6
  const std::vector<uint16_t> expected{1, 2, 3, 2, 3, 5, 6};
  EXPECT_EQ(reached, expected);
  EXPECT_LT(g.pos().head<2>().norm(), 1.0);  // RTL came home
}

}  // namespace
}  // namespace skyweave::autopilot
