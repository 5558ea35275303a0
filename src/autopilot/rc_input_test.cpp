// RcInput: RC_CHANNELS_OVERRIDE and MANUAL_CONTROL become pilot sticks (seen in RC_CHANNELS and SYS_STATUS's
// RC-receiver bit), an all-released override and RC_OVERRIDE_TIME release them, and input for another
// vehicle is ignored.
#include <gtest/gtest.h>

#include "skyweave/mavlink/enums.hpp"
#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kRequestMessage = mavlink::to_wire(mavlink::MavCmd::RequestMessage);
constexpr uint32_t kRcReceiver = 0x10000;  // MAV_SYS_STATUS_SENSOR_RC_RECEIVER

mavlink::RcChannels rc_channels(Gcs& g) {
  g.frames.clear();
  EXPECT_EQ(g.command(kRequestMessage, mavlink::RcChannels::kId), kAccepted);
  g.run(0.01);
  const auto r = g.received<mavlink::RcChannels>();
  EXPECT_FALSE(r.empty());
  return r.empty() ? mavlink::RcChannels{} : r.back();
}

bool rc_receiver_enabled(Gcs& g) {
  g.frames.clear();
  g.run(0.6);  // SYS_STATUS streams at 2 Hz
  const auto s = g.received<mavlink::SysStatus>();
  EXPECT_FALSE(s.empty());
  return !s.empty() && (s.back().onboard_control_sensors_enabled & kRcReceiver) != 0;
}

TEST(RcInput, OverrideSetsSticksAndExpires) {
  Gcs g;
  g.keep_frames = true;
  g.rc(1900, 1100, 1500, 1500);
  g.step();
  mavlink::RcChannels rc = rc_channels(g);
  EXPECT_EQ(rc.chan1_raw, 1900);  // full right roll reads back at the top of the range
  EXPECT_EQ(rc.chan2_raw, 1100);
  EXPECT_EQ(rc.rssi, 255);
  EXPECT_TRUE(rc_receiver_enabled(g));
  g.run(3.0);  // RC_OVERRIDE_TIME 3 s since the last override
  rc = rc_channels(g);
  EXPECT_EQ(rc.chan1_raw, 1500);
  EXPECT_EQ(rc.rssi, 0);
  EXPECT_FALSE(rc_receiver_enabled(g));
}

TEST(RcInput, ReleasedOverrideDropsInputAtOnce) {
  Gcs g;
  g.keep_frames = true;
  g.rc(1500, 1500, 1500, 1500);
  g.step();
  EXPECT_EQ(rc_channels(g).rssi, 255);
  g.rc(0, 0, 0, 0);  // 0 releases every channel
  g.step();
  EXPECT_EQ(rc_channels(g).rssi, 0);
}

TEST(RcInput, ManualControlForUsOnly) {
  Gcs g;
  g.keep_frames = true;
  mavlink::ManualControl m;
  m.target = 2;  // another vehicle
  m.x = 0;
  m.y = 1000;
  m.z = 500;
  m.r = 0;
  g.send(m);
  g.step();
  EXPECT_EQ(rc_channels(g).rssi, 0);
  m.target = 1;
  g.send(m);
  g.step();
  const mavlink::RcChannels rc = rc_channels(g);
  EXPECT_EQ(rc.rssi, 255);
  EXPECT_EQ(rc.chan1_raw, 1900);  // y = 1000: full right roll
  EXPECT_EQ(rc.chan3_raw, 1500);  // z = 500: half throttle (1100..1900)
}

}  // namespace
}  // namespace skyweave::autopilot
