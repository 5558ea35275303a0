// FlightCommands: SET_MODE (no ACK) honours only custom modes for this system, DO_SET_MODE needs the custom-mode
// flag, commands that change mode fail when the mode refuses, MISSION_START takes no parameters, DO_CHANGE_SPEED
// only in waypoint modes, and the ground station's HEARTBEAT (SYSID_MYGCS) is what keeps the GCS failsafe away.
#include <gtest/gtest.h>

#include <limits>

#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

mavlink::SetMode set_mode_msg(uint8_t target, uint8_t base_mode, uint32_t custom_mode) {
  mavlink::SetMode m;
  m.target_system = target;
  m.base_mode = base_mode;
  m.custom_mode = custom_mode;
  return m;
}

TEST(FlightCommands, SetModeMessageNeedsCustomFlagAndOurSystem) {
  Gcs g;
  g.acks.clear();
  g.send(set_mode_msg(2, 1, 5));  // another vehicle
  g.send(set_mode_msg(1, 0, 5));  // no CUSTOM_MODE_ENABLED
  g.run(0.05);
  EXPECT_EQ(g.copter.truth().mode_name, "STABILIZE");
  g.send(set_mode_msg(1, 1, 5));
  g.run(0.05);
  EXPECT_EQ(g.copter.truth().mode_name, "LOITER");
  EXPECT_TRUE(g.acks.empty());  // SET_MODE is never acknowledged
}

TEST(FlightCommands, ModeCommandsReportTheModesAnswer) {
  Gcs g;
  EXPECT_EQ(g.command(176, 0.0f, 5.0f), kDenied);  // DO_SET_MODE without the custom-mode flag
  EXPECT_EQ(g.command(176, 1.0f, 8.0f), kFailed);  // 8 is no mode
  EXPECT_EQ(g.command(189), kFailed);              // DO_LAND_START: AUTO_RTL is not implemented
  EXPECT_EQ(g.command(17), kAccepted);             // NAV_LOITER_UNLIM
  EXPECT_EQ(g.copter.truth().mode_name, "LOITER");
  EXPECT_EQ(g.command(300, 1.0f), kDenied);        // MISSION_START with a first item
  EXPECT_EQ(g.command(178, 1.0f, 5.0f), kFailed);  // DO_CHANGE_SPEED in LOITER
  EXPECT_EQ(g.command(178, 4.0f, 5.0f), kDenied);  // unknown speed type
  ASSERT_EQ(g.set_mode(4), kAccepted);
  EXPECT_EQ(g.command(178, 1.0f, 5.0f), kAccepted);
}

// Parameters that are no integer of the right range are refused, not cast (undefined behaviour; found by
// fuzz/copter_fuzz.cpp: DO_SET_MODE with param1 = -12106.9).
TEST(FlightCommands, ParametersOutsideTheirIntegerRangeAreDenied) {
  Gcs g;
  EXPECT_EQ(g.command(176, -12106.9f, 5.0f), kDenied);                                   // DO_SET_MODE
  EXPECT_EQ(g.command(176, 1.0f, std::numeric_limits<float>::quiet_NaN()), kDenied);
  EXPECT_EQ(g.command(176, 1.0f, 1e20f), kDenied);
  EXPECT_EQ(g.command(511, -5.0f, 100000.0f), kDenied);                                  // SET_MESSAGE_INTERVAL
  EXPECT_EQ(g.command(511, 33.0f, std::numeric_limits<float>::quiet_NaN()), kDenied);
  EXPECT_EQ(g.command(512, 1e12f), kDenied);                                             // REQUEST_MESSAGE
  EXPECT_EQ(g.command(510, -1.0f), kDenied);                                             // GET_MESSAGE_INTERVAL
  EXPECT_EQ(g.command(224, 1e9f), kFailed);                                              // DO_SET_MISSION_CURRENT
  EXPECT_EQ(g.copter.truth().mode_name, "STABILIZE");
  EXPECT_EQ(g.command(176, 1.0f, 5.0f), kAccepted);
}

TEST(FlightCommands, GcsHeartbeatCountsOnlyFromSysidMygcs) {
  CopterConfig cfg = Gcs::make_config();
  cfg.param_overrides = {{"FS_GCS_ENABLE", 1}};
  Gcs g(cfg);  // sends as system 255 = SYSID_MYGCS
  ExtraLink stranger(g.copter, 200, 190);
  mavlink::Heartbeat hb;
  hb.type = 6;  // MAV_TYPE_GCS
  g.send(hb);
  ASSERT_EQ(g.set_mode(4), kAccepted);
  ASSERT_EQ(g.arm(), kAccepted);
  ASSERT_EQ(g.takeoff(5.0f), kAccepted);
  for (int i = 0; i < 10; ++i) {  // 10 s, twice FS_GCS_TIMEOUT: the beats keep the failsafe away
    g.send(hb);
    run_with(g, stranger, 1.0);
  }
  ASSERT_EQ(g.copter.truth().mode_name, "GUIDED");
  // only a stranger beats now: FS_GCS_TIMEOUT (5 s) runs out
  for (int i = 0; i < 16 && g.copter.truth().mode_name == "GUIDED"; ++i) {
    stranger.send(hb);
    run_with(g, stranger, 0.5);
  }
  EXPECT_EQ(g.copter.truth().mode_name, "RTL");
  EXPECT_TRUE(g.has_text("GCS Failsafe"));
}

}  // namespace
}  // namespace skyweave::autopilot
