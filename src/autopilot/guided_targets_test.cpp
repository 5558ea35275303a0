// GuidedTargets: SET_POSITION_TARGET_LOCAL_NED in body-offset and local frames and velocity targets steer
// GUIDED, targets are ignored in other modes, DO_REPOSITION switches to GUIDED only when asked, and reaching a
// position target is reported as MISSION_ITEM_REACHED seq 0 on every link.
#include <gtest/gtest.h>

#include <limits>

#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kPosOnly = 0x0FF8, kVelOnly = 0x0FC7;

mavlink::SetPositionTargetLocalNed local_target(uint8_t frame, uint16_t mask, float x, float y, float z) {
  mavlink::SetPositionTargetLocalNed t;
  t.target_system = 1;
  t.target_component = 1;
  t.coordinate_frame = frame;
  t.type_mask = mask;
  t.x = x;
  t.y = y;
  t.z = z;
  return t;
}

TEST(GuidedTargets, LocalNedPositionIsFlownAndArrivalReportedOnEveryLink) {
  Gcs g;
  g.take_off_guided(10.0f);
  ExtraLink other(g.copter, 254, 190);
  g.keep_frames = true;
  g.frames.clear();
  g.send(local_target(1, kPosOnly, 15.0f, -5.0f, -12.0f));  // LOCAL_NED: 12 m up
  run_with(g, other, 15.0);
  EXPECT_NEAR(g.pos().x(), 15.0, 0.5);
  EXPECT_NEAR(g.pos().y(), -5.0, 0.5);
  EXPECT_NEAR(g.pos().z(), -12.0, 0.5);
  const auto mine = g.received<mavlink::MissionItemReached>();
  const auto theirs = other.received<mavlink::MissionItemReached>();
  ASSERT_EQ(mine.size(), 1u);
  EXPECT_EQ(mine[0].seq, 0);
  EXPECT_EQ(theirs.size(), 1u);
}

TEST(GuidedTargets, BodyOffsetFollowsTheHeadingAndVelocityMoves) {
  Gcs g;
  g.take_off_guided(10.0f);
  EXPECT_EQ(g.command(115, 90.0f), kAccepted);  // CONDITION_YAW: face east
  g.run(6.0);
  const Vec3 start = g.pos();
  g.send(local_target(9, kPosOnly, 10.0f, 0.0f, 0.0f));  // BODY_OFFSET_NED: 10 m ahead = east
  g.run(10.0);
  EXPECT_NEAR(g.pos().y() - start.y(), 10.0, 0.7);
  EXPECT_NEAR(g.pos().x() - start.x(), 0.0, 0.7);
  mavlink::SetPositionTargetLocalNed v = local_target(1, kVelOnly, 0, 0, 0);
  v.vx = 2.0f;
  const double x0 = g.pos().x();
  for (int i = 0; i < 4; ++i) {  // GUID_TIMEOUT is 3 s: keep streaming the velocity
    g.send(v);
    g.run(0.5);
  }
  EXPECT_GT(g.pos().x() - x0, 2.0);
}

// ArduPilot holds altitudes as int32 centimetres (AP_Common/Location.h): beyond that, or not a number, a target is
// no place, and taking it made the copter climb for ever.
TEST(GuidedTargets, TargetsNoLocationCanHoldAreIgnoredAndTakeoffRefused) {
  Gcs g;
  ASSERT_EQ(g.set_mode(4), kAccepted);
  ASSERT_EQ(g.arm(), kAccepted);
  EXPECT_EQ(g.takeoff(3.4e38f), kFailed);
  EXPECT_EQ(g.takeoff(std::numeric_limits<float>::infinity()), kFailed);
  EXPECT_EQ(g.takeoff(10.0f), kAccepted);
  g.run(12.0);
  const Vec3 start = g.pos();
  mavlink::SetPositionTargetGlobalInt far_up;
  far_up.target_system = 1;
  far_up.target_component = 1;
  far_up.coordinate_frame = 6;  // GLOBAL_RELATIVE_ALT_INT
  far_up.type_mask = kPosOnly;
  far_up.lat_int = 430007550;
  far_up.lon_int = -787760230;
  far_up.alt = std::numeric_limits<float>::infinity();
  g.send(far_up);
  far_up.alt = 3.0e8f;  // 300 000 km
  g.send(far_up);
  g.send(local_target(1, kPosOnly, 0.0f, 0.0f, -3.0e38f));
  g.send(local_target(1, kVelOnly, 0.0f, 0.0f, 0.0f));  // then a stop, so only the bad targets could move it
  mavlink::SetPositionTargetLocalNed nan_vel = local_target(1, kVelOnly, 0, 0, 0);
  nan_vel.vz = std::numeric_limits<float>::quiet_NaN();
  g.send(nan_vel);
  g.run(5.0);
  EXPECT_NEAR(g.pos().z(), start.z(), 0.5);
  EXPECT_TRUE(g.pos().allFinite());
}

TEST(GuidedTargets, TargetsOutsideGuidedAreIgnored) {
  Gcs g;
  g.take_off_guided(10.0f);
  ASSERT_EQ(g.set_mode(5), kAccepted);  // LOITER
  const Vec3 start = g.pos();
  g.send(local_target(1, kPosOnly, 30.0f, 0.0f, -10.0f));
  g.run(5.0);
  EXPECT_NEAR(g.pos().x(), start.x(), 0.5);
  EXPECT_EQ(g.copter.truth().mode_name, "LOITER");
}

TEST(GuidedTargets, RepositionChangesModeOnlyWhenAsked) {
  Gcs g;
  g.take_off_guided(10.0f);
  ASSERT_EQ(g.set_mode(5), kAccepted);
  const GeoPoint p = LocalFrame(kHome).to_geo(Vec3(20.0, 0.0, 0.0));
  mavlink::CommandInt c;
  c.target_system = 1;
  c.target_component = 1;
  c.command = 192;
  c.frame = 6;
  c.param1 = -1.0f;
  c.x = static_cast<int32_t>(std::llround(p.lat_deg * 1e7));
  c.y = static_cast<int32_t>(std::llround(p.lon_deg * 1e7));
  c.z = 10.0f;
  EXPECT_EQ(g.await_ack(c, 192), kDenied);  // no CHANGE_MODE flag outside GUIDED
  EXPECT_EQ(g.copter.truth().mode_name, "LOITER");
  c.param2 = 1.0f;  // MAV_DO_REPOSITION_FLAGS_CHANGE_MODE
  EXPECT_EQ(g.await_ack(c, 192), kAccepted);
  EXPECT_EQ(g.copter.truth().mode_name, "GUIDED");
  g.run(12.0);
  EXPECT_NEAR(g.pos().x(), 20.0, 0.7);
  EXPECT_EQ(g.command(192, -1.0f, 1.0f), kUnsupported);  // over COMMAND_LONG there is no frame
}

}  // namespace
}  // namespace skyweave::autopilot
