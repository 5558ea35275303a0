// TelemetryService: stream rates are per link (SET_MESSAGE_INTERVAL, REQUEST_DATA_STREAM and SRn_ parameters
// change only their own channel), MESSAGE_INTERVAL reports what is in force, and one-off requests are answered
// once on the asking link only.
#include <gtest/gtest.h>

#include "skyweave/mavlink/enums.hpp"
#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kSetMessageInterval = mavlink::to_wire(mavlink::MavCmd::SetMessageInterval);
constexpr uint16_t kGetMessageInterval = mavlink::to_wire(mavlink::MavCmd::GetMessageInterval);
constexpr uint16_t kRequestMessage = mavlink::to_wire(mavlink::MavCmd::RequestMessage);
constexpr uint16_t kGetHomePosition = mavlink::to_wire(mavlink::MavCmd::GetHomePosition);

std::vector<uint32_t> ids_of(const ExtraLink& link) {
  std::vector<uint32_t> ids;
  for (const auto& f : link.frames) ids.push_back(f.msgid);
  return ids;
}

TEST(TelemetryService, MessageIntervalChangesOnlyTheAskingLink) {
  Gcs g;
  ExtraLink other(g.copter, 254, 190);
  EXPECT_EQ(g.command(kSetMessageInterval, mavlink::VfrHud::kId, 50000.0f), kAccepted);  // 20 Hz on g's link
  g.msgids.clear();
  other.frames.clear();
  run_with(g, other, 2.0);
  EXPECT_NEAR(count_of(g.msgids, mavlink::VfrHud::kId), 40, 1);
  EXPECT_NEAR(count_of(ids_of(other), mavlink::VfrHud::kId), 8, 1);  // default 4 Hz
}

TEST(TelemetryService, GetMessageIntervalReportsOverrideOffAndUnstreamable) {
  Gcs g;
  g.keep_frames = true;
  auto interval_of = [&](float msgid) {
    g.frames.clear();
    EXPECT_EQ(g.command(kGetMessageInterval, msgid), kAccepted);
    const auto r = g.received<mavlink::MessageInterval>();
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? -2 : r[0].interval_us;
  };
  EXPECT_EQ(interval_of(mavlink::Attitude::kId), 100000);  // default 10 Hz
  EXPECT_EQ(g.command(kSetMessageInterval, mavlink::Attitude::kId, 250000.0f), kAccepted);
  EXPECT_EQ(interval_of(mavlink::Attitude::kId), 250000);
  EXPECT_EQ(g.command(kSetMessageInterval, mavlink::Attitude::kId, -1.0f), kAccepted);
  EXPECT_EQ(interval_of(mavlink::Attitude::kId), -1);
  EXPECT_EQ(g.command(kSetMessageInterval, mavlink::Attitude::kId, 0.0f), kAccepted);  // back to the default
  EXPECT_EQ(interval_of(mavlink::Attitude::kId), 100000);
  EXPECT_EQ(interval_of(mavlink::CommandAck::kId), 0);  // not streamable
}

// A step skips the links' telemetry while the service knows nothing is due: a link opened mid-run and an interval
// made faster mid-run must still be served from the very next step, not from the old next-due time.
TEST(TelemetryService, ANewLinkAndAFasterIntervalAreServedFromTheNextStep) {
  Gcs g;
  for (int i = 0; i < 41; ++i) g.step();  // just past a 10 Hz send: the next message is ~100 ms away
  ExtraLink other(g.copter, 254, 190);
  g.step();
  other.drain();
  EXPECT_EQ(count_of(ids_of(other), mavlink::Heartbeat::kId), 1);  // a new link's streams start at once
  EXPECT_EQ(g.command(kSetMessageInterval, mavlink::Attitude::kId, 2500.0f), kAccepted);  // every 400 Hz loop
  g.msgids.clear();
  for (int i = 0; i < 20; ++i) g.step();
  EXPECT_GE(count_of(g.msgids, mavlink::Attitude::kId), 19);
}

TEST(TelemetryService, StreamParameterRatesItsOwnChannel) {
  Gcs g;                                // channel 0
  ExtraLink other(g.copter, 254, 190);  // channel 1
  g.set_param("SR1_EXTRA3", 5.0f);      // SYSTEM_TIME (not streamed by default), BATTERY_STATUS, VIBRATION, EKF_STATUS_REPORT on channel 1
  g.msgids.clear();
  other.frames.clear();
  run_with(g, other, 2.0);
  EXPECT_NEAR(count_of(ids_of(other), mavlink::SystemTime::kId), 10, 1);
  EXPECT_EQ(count_of(g.msgids, mavlink::SystemTime::kId), 0);
}

TEST(TelemetryService, RequestMessageAnswersOnceOnTheAskingLink) {
  Gcs g;
  ExtraLink other(g.copter, 254, 190);
  g.msgids.clear();
  EXPECT_EQ(g.command(kRequestMessage, mavlink::SystemTime::kId), kAccepted);
  other.drain();
  g.run(0.5);
  other.drain();
  EXPECT_EQ(count_of(g.msgids, mavlink::SystemTime::kId), 1);
  EXPECT_EQ(count_of(ids_of(other), mavlink::SystemTime::kId), 0);
  EXPECT_EQ(g.command(kRequestMessage, mavlink::CommandAck::kId), kFailed);  // not a message we build
  g.msgids.clear();
  other.frames.clear();
  EXPECT_EQ(g.command(kGetHomePosition), kAccepted);
  other.drain();
  EXPECT_EQ(count_of(g.msgids, mavlink::HomePosition::kId), 1);
  EXPECT_EQ(count_of(ids_of(other), mavlink::HomePosition::kId), 0);
}

TEST(TelemetryService, HomeChangeIsSentOnEveryLink) {
  Gcs g;
  ExtraLink other(g.copter, 254, 190);
  g.keep_frames = true;
  EXPECT_EQ(g.set_mode(4), kAccepted);
  EXPECT_EQ(g.arm(), kAccepted);  // arming sets home
  other.drain();
  g.run(0.1);
  other.drain();
  const auto mine = g.received<mavlink::HomePosition>();
  const auto theirs = other.received<mavlink::HomePosition>();
  ASSERT_EQ(mine.size(), 1u);
  ASSERT_EQ(theirs.size(), 1u);
  EXPECT_EQ(mine[0].latitude, static_cast<int32_t>(std::llround(kHome.lat_deg * 1e7)));
  EXPECT_EQ(theirs[0].altitude, mine[0].altitude);
}

}  // namespace
}  // namespace skyweave::autopilot
