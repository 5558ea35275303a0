#include "skyweave/mission/mission_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skyweave::mission {
namespace {

using mavlink::to_wire;
using mavlink::MavCmd;
using mavlink::MavFrame;
using mavlink::MavMissionType;

TEST(MissionItem, ScalesXyByFrameAndCommand) {
  MissionItem global = make_item(to_wire(MavCmd::NavWaypoint), to_wire(MavFrame::GlobalRelativeAlt), 43.000755, -78.776023, 10.0);
  EXPECT_EQ(global.x, 430007550);
  EXPECT_EQ(global.y, -787760230);
  EXPECT_DOUBLE_EQ(global.param5(), 43.000755);
  EXPECT_DOUBLE_EQ(global.param6(), -78.776023);

  MissionItem local = make_item(to_wire(MavCmd::NavWaypoint), 1 /* LOCAL_NED */, 12.5, -3.25, -5.0);
  EXPECT_EQ(local.x, 125000);
  EXPECT_EQ(local.y, -32500);
  EXPECT_DOUBLE_EQ(local.param6(), -3.25);

  MissionItem digicam = make_item(203 /* DO_DIGICAM_CONTROL */, to_wire(MavFrame::Mission), 1.0, 7.0, 0.0);
  EXPECT_EQ(digicam.x, 1);
  EXPECT_EQ(digicam.y, 7);

  MissionItem speed = make_item(to_wire(MavCmd::DoChangeSpeed), to_wire(MavFrame::Mission), 0.0, 0.0, 0.0);
  EXPECT_EQ(xy_scale(speed.frame, speed.command), 1e7);
}

TEST(MissionItem, NanIsUnsetAndOverflowIsRefused) {
  MissionItem it;
  ASSERT_TRUE(it.set_param5(std::nan("")));
  EXPECT_EQ(it.x, kUnsetXy);
  EXPECT_TRUE(std::isnan(it.param5()));
  it.x = 5;
  EXPECT_FALSE(it.set_param5(300.0));  // 3e9 does not fit int32
  EXPECT_EQ(it.x, 5);
  EXPECT_TRUE(it.set_param5(-214.0));
  EXPECT_EQ(it.x, -2140000000);
}

TEST(MissionItem, EqualityTreatsNanAsEqual) {
  MissionItem a = make_item(to_wire(MavCmd::NavTakeoff), to_wire(MavFrame::GlobalRelativeAlt), 1.0, 2.0, 10.0, {0, 0, 0, NAN});
  MissionItem b = a;
  EXPECT_EQ(a, b);
  b.param4 = 0.0f;
  EXPECT_NE(a, b);
  b = a;
  b.z = 10.5f;
  EXPECT_NE(a, b);
  b = a;
  b.autocontinue = 0;
  EXPECT_NE(a, b);
}

TEST(MissionItem, HomeItemAsArduPilotStoresIt) {
  const MissionItem h = make_home_item(-35.363261, 149.165230, 584.0);
  EXPECT_EQ(h.seq, 0);
  EXPECT_EQ(h.command, to_wire(MavCmd::NavWaypoint));
  EXPECT_EQ(h.frame, to_wire(MavFrame::Global));
  EXPECT_EQ(h.current, 1);
  EXPECT_EQ(h.x, -353632610);
  EXPECT_EQ(h.y, 1491652300);
  EXPECT_FLOAT_EQ(h.z, 584.0f);
}

TEST(MissionPlan, FenceAndRallyAsProtocolItems) {
  GeoFence fence;
  fence.polygons.push_back(FencePolygon{{{1.0, 2.0}, {1.0, 2.001}, {1.001, 2.001}}, false});
  fence.circles.push_back(FenceCircle{{1.0005, 2.0005}, 150.0, true});
  const auto f = fence_items(fence);
  ASSERT_EQ(f.size(), 4u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(f[i].command, to_wire(MavCmd::NavFencePolygonVertexExclusion));
    EXPECT_FLOAT_EQ(f[i].param1, 3.0f);
    EXPECT_EQ(f[i].seq, i);
    EXPECT_EQ(f[i].mission_type, to_wire(MavMissionType::Fence));
  }
  EXPECT_EQ(f[1].y, 20010000);
  EXPECT_EQ(f[3].command, to_wire(MavCmd::NavFenceCircleInclusion));
  EXPECT_FLOAT_EQ(f[3].param1, 150.0f);
  EXPECT_EQ(f[3].x, 10005000);

  const auto r = rally_items({RallyPoint{1.0, 2.0, 30.0}, RallyPoint{1.5, 2.5, 40.0}});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].seq, 1);
  EXPECT_EQ(r[1].command, to_wire(MavCmd::NavRallyPoint));
  EXPECT_EQ(r[1].frame, to_wire(MavFrame::GlobalRelativeAlt));
  EXPECT_EQ(r[1].mission_type, to_wire(MavMissionType::Rally));
  EXPECT_FLOAT_EQ(r[1].z, 40.0f);
}

TEST(MissionPlan, CommandNames) {
  EXPECT_EQ(command_name(22), "NAV_TAKEOFF");
  EXPECT_EQ(command_name(177), "DO_JUMP");
  EXPECT_EQ(command_name(31000), "MAV_CMD 31000");
}

}  // namespace
}  // namespace skyweave::mission
