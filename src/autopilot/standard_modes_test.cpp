// StandardModes: AVAILABLE_MODES answers on the asking link only, CURRENT_MODE carries the MAV_STANDARD_MODE of
// the current mode (ArduPilot Copter mode.h), and the mode set never changes (monitor sequence 0).
#include <gtest/gtest.h>

#include "skyweave/mavlink/enums.hpp"
#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kRequestMessage = mavlink::to_wire(mavlink::MavCmd::RequestMessage);

mavlink::CurrentMode current_mode(Gcs& g) {
  g.frames.clear();
  EXPECT_EQ(g.command(kRequestMessage, mavlink::CurrentMode::kId), kAccepted);
  g.run(0.01);
  const auto r = g.received<mavlink::CurrentMode>();
  EXPECT_FALSE(r.empty());
  return r.empty() ? mavlink::CurrentMode{} : r.back();
}

TEST(StandardModes, AvailableModesGoOnlyToTheAskingLink) {
  Gcs g;
  ExtraLink other(g.copter, 254, 190);
  g.keep_frames = true;
  ASSERT_EQ(g.command(kRequestMessage, mavlink::AvailableModes::kId, 0.0f), kAccepted);
  other.drain();
  const auto mine = g.received<mavlink::AvailableModes>();
  ASSERT_FALSE(mine.empty());
  EXPECT_EQ(mine.size(), mine[0].number_modes);
  EXPECT_TRUE(other.received<mavlink::AvailableModes>().empty());
  EXPECT_EQ(g.command(kRequestMessage, mavlink::AvailableModes::kId, -1.0f), kFailed);
}

TEST(StandardModes, CurrentModeNamesTheStandardMode) {
  Gcs g;
  g.keep_frames = true;
  mavlink::CurrentMode m = current_mode(g);
  EXPECT_EQ(m.custom_mode, 0u);   // STABILIZE
  EXPECT_EQ(m.standard_mode, 0);  // NON_STANDARD
  ASSERT_EQ(g.set_mode(2), kAccepted);
  m = current_mode(g);
  EXPECT_EQ(m.custom_mode, 2u);   // ALT_HOLD
  EXPECT_EQ(m.standard_mode, 4);  // ALTITUDE_HOLD
  EXPECT_EQ(m.intended_custom_mode, 2u);
  ASSERT_EQ(g.set_mode(16), kAccepted);
  EXPECT_EQ(current_mode(g).standard_mode, 1);  // POSHOLD = POSITION_HOLD
}

TEST(StandardModes, MonitorSequenceStaysZero) {
  Gcs g;
  g.keep_frames = true;
  ASSERT_EQ(g.command(kRequestMessage, mavlink::AvailableModesMonitor::kId), kAccepted);
  ASSERT_EQ(g.set_mode(5), kAccepted);
  ASSERT_EQ(g.command(kRequestMessage, mavlink::AvailableModesMonitor::kId), kAccepted);
  g.run(0.01);
  const auto r = g.received<mavlink::AvailableModesMonitor>();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].seq, 0);
  EXPECT_EQ(r[1].seq, 0);
}

}  // namespace
}  // namespace skyweave::autopilot
