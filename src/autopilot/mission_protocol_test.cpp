// MissionProtocol: one upload at a time from one sender (others are DENIED, also downloads meanwhile), an upload
// ends when its link closes, only mission type 0 is served, the legacy MISSION_REQUEST hint comes once per link,
// and DO_SET_MISSION_CURRENT / MISSION_SET_CURRENT move the cursor reported in MISSION_CURRENT.
#include <gtest/gtest.h>

#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kWp = 16, kTakeoff = 22, kLand = 21;
constexpr uint8_t kAccepted0 = 0, kUnsupportedType = 3, kDeniedResult = 14;

mavlink::MissionCount count_msg(uint16_t n, uint8_t type = 0) {
  mavlink::MissionCount c;
  c.target_system = 1;
  c.target_component = 1;
  c.count = n;
  c.mission_type = type;
  return c;
}

TEST(MissionProtocol, SecondSenderIsDeniedWhileAnUploadRuns) {
  Gcs g;
  ExtraLink other(g.copter, 254, 190);
  g.keep_frames = true;
  g.send(count_msg(3));
  g.step();
  other.send(count_msg(2));
  mavlink::MissionRequestList rl;
  rl.target_system = 1;
  rl.target_component = 1;
  other.send(rl);
  run_with(g, other, 0.05);
  const auto acks = other.received<mavlink::MissionAck>();
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].type, kDeniedResult);
  EXPECT_EQ(acks[1].type, kDeniedResult);
  EXPECT_TRUE(other.received<mavlink::MissionRequest>().empty());
  const auto reqs = g.received<mavlink::MissionRequest>();
  ASSERT_EQ(reqs.size(), 1u);
  EXPECT_EQ(reqs[0].target_system, 255);
  EXPECT_EQ(reqs[0].seq, 0);
}

TEST(MissionProtocol, ClosingTheUploadingLinkEndsTheUpload) {
  Gcs g;
  ExtraLink uploader(g.copter, 254, 190);
  uploader.send(count_msg(3));
  run_with(g, uploader, 0.05);
  ASSERT_EQ(uploader.received<mavlink::MissionRequest>().size(), 1u);
  g.copter.close_channel(uploader.ch);
  g.run(1.1);  // the re-request finds the link gone
  g.keep_frames = true;
  ASSERT_EQ(g.upload({g.item(1, kTakeoff, 0, 0, 10), g.item(2, kLand, 0, 0, 0)}), kAccepted0);
}

TEST(MissionProtocol, OnlyMissionTypeZeroIsServed) {
  Gcs g;
  g.keep_frames = true;
  g.send(count_msg(2, 1));  // fence
  g.run(0.05);
  const auto acks = g.received<mavlink::MissionAck>();
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, kUnsupportedType);
  EXPECT_EQ(acks[0].mission_type, 1);
  EXPECT_TRUE(g.received<mavlink::MissionRequest>().empty());
}

TEST(MissionProtocol, LegacyRequestHintOncePerLink) {
  Gcs g;
  ExtraLink other(g.copter, 254, 190);
  ASSERT_EQ(g.upload({g.item(1, kTakeoff, 0, 0, 10), g.item(2, kWp, 20, 0, 10)}), kAccepted0);
  mavlink::MissionRequest r;
  r.target_system = 1;
  r.target_component = 1;
  for (uint16_t seq = 0; seq < 3; ++seq) {
    r.seq = seq;
    g.send(r);
    other.send(r);
  }
  g.texts.clear();
  g.keep_frames = true;
  g.frames.clear();
  run_with(g, other, 0.05);
  const std::string hint = "got MISSION_REQUEST; use MISSION_REQUEST_INT!";
  EXPECT_EQ(std::count(g.texts.begin(), g.texts.end(), hint), 1);
  int other_hints = 0;
  for (const auto& t : other.received<mavlink::Statustext>()) other_hints += mavlink::get_string(t.text) == hint;
  EXPECT_EQ(other_hints, 1);
  const auto items = other.received<mavlink::MissionItem>();  // legacy requests get legacy items
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[2].seq, 2);
  EXPECT_EQ(items[2].target_system, 254);
}

TEST(MissionProtocol, SetCurrentMovesTheCursor) {
  Gcs g;
  ASSERT_EQ(g.upload({g.item(1, kTakeoff, 0, 0, 10), g.item(2, kWp, 20, 0, 10), g.item(3, kLand, 0, 0, 0)}),
            kAccepted0);
  g.keep_frames = true;
  g.frames.clear();
  EXPECT_EQ(g.command(224, 2.0f), kAccepted);  // DO_SET_MISSION_CURRENT
  g.run(0.01);
  auto current = g.received<mavlink::MissionCurrent>();
  ASSERT_FALSE(current.empty());
  EXPECT_EQ(current.back().seq, 2);
  EXPECT_EQ(current.back().total, 3);
  EXPECT_EQ(g.command(224, 9.0f), kFailed);  // past the end
  mavlink::MissionSetCurrent sc;
  sc.target_system = 1;
  sc.target_component = 1;
  sc.seq = 3;
  g.frames.clear();
  g.send(sc);
  g.run(0.01);
  current = g.received<mavlink::MissionCurrent>();
  ASSERT_EQ(current.size(), 1u);
  EXPECT_EQ(current[0].seq, 3);
}

}  // namespace
}  // namespace skyweave::autopilot
