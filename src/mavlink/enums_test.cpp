// The typed enums are the one definition of each MAVLink number, so they are checked here against the
// published values: message_definitions/v1.0/common.xml (MAV_CMD, MAV_RESULT, MAV_FRAME, POSITION_TARGET_TYPEMASK)
// and ardupilotmega.xml (COPTER_MODE), written out as literals on purpose.
#include "skyweave/mavlink/enums.hpp"

#include <gtest/gtest.h>

#include "skyweave/mavlink/copter_mode.hpp"

namespace skyweave::mavlink {
namespace {

TEST(Enums, MavCmdMatchesCommonXml) {
  EXPECT_EQ(to_wire(MavCmd::NavWaypoint), 16);
  EXPECT_EQ(to_wire(MavCmd::NavLoiterTurns), 18);
  EXPECT_EQ(to_wire(MavCmd::NavLast), 95);
  EXPECT_EQ(to_wire(MavCmd::ConditionYaw), 115);
  EXPECT_EQ(to_wire(MavCmd::DoSetMode), 176);
  EXPECT_EQ(to_wire(MavCmd::DoReposition), 192);
  EXPECT_EQ(to_wire(MavCmd::DoSetMissionCurrent), 224);
  EXPECT_EQ(to_wire(MavCmd::ComponentArmDisarm), 400);
  EXPECT_EQ(to_wire(MavCmd::RequestMessage), 512);
  EXPECT_EQ(to_wire(MavCmd::NavRallyPoint), 5100);
}

TEST(Enums, NavCommandsEndAtNavLastInclusive) {
  // AP_Mission::is_nav_cmd: id <= MAV_CMD_NAV_LAST
  EXPECT_TRUE(is_nav_command(16));
  EXPECT_TRUE(is_nav_command(93));
  EXPECT_TRUE(is_nav_command(95));
  EXPECT_FALSE(is_nav_command(96));
  EXPECT_FALSE(is_nav_command(112));  // CONDITION_DELAY
  EXPECT_FALSE(is_nav_command(177));  // DO_JUMP
}

TEST(Enums, MavResultAndFrameMatchCommonXml) {
  EXPECT_EQ(to_wire(MavResult::Accepted), 0);
  EXPECT_EQ(to_wire(MavResult::Denied), 2);
  EXPECT_EQ(to_wire(MavResult::InProgress), 5);
  EXPECT_EQ(to_wire(MavFrame::Global), 0);
  EXPECT_EQ(to_wire(MavFrame::GlobalRelativeAlt), 3);
  EXPECT_EQ(to_wire(MavFrame::GlobalInt), 5);
  EXPECT_EQ(to_wire(MavFrame::BodyOffsetNed), 9);
  EXPECT_EQ(to_wire(MavFrame::GlobalTerrainAltInt), 11);
}

TEST(Enums, PositionTargetTypemaskMatchesCommonXml) {
  EXPECT_EQ(to_wire(kIgnorePositionMask), 0x7);
  EXPECT_EQ(to_wire(kIgnoreVelocityMask), 0x38);
  EXPECT_EQ(to_wire(kIgnoreAccelerationMask), 0x1C0);
  EXPECT_EQ(to_wire(PositionTargetTypemask::ForceSet), 0x200);
  EXPECT_EQ(to_wire(PositionTargetTypemask::YawIgnore), 0x400);
  EXPECT_EQ(to_wire(PositionTargetTypemask::YawRateIgnore), 0x800);
  // position only, as ground stations send a go-to: everything but x/y/z ignored
  EXPECT_EQ(to_wire(kIgnoreVelocityMask | kIgnoreAccelerationMask | PositionTargetTypemask::YawIgnore |
                    PositionTargetTypemask::YawRateIgnore),
            0x0DF8);
}

TEST(Enums, CopterModeMatchesArdupilotmegaXml) {
  EXPECT_EQ(static_cast<uint32_t>(CopterMode::Stabilize), 0u);
  EXPECT_EQ(static_cast<uint32_t>(CopterMode::Auto), 3u);
  EXPECT_EQ(static_cast<uint32_t>(CopterMode::Guided), 4u);
  EXPECT_EQ(static_cast<uint32_t>(CopterMode::Land), 9u);
  EXPECT_EQ(static_cast<uint32_t>(CopterMode::SmartRtl), 21u);
  EXPECT_EQ(static_cast<uint32_t>(CopterMode::AutoRtl), 27u);
}

}  // namespace
}  // namespace skyweave::mavlink
