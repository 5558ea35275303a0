// TimeSync: a TIMESYNC request (tc1 = 0) is answered on the asking link with the vehicle's time and the
// request's ts1, addressed to the requester; replies (tc1 != 0) are not answered.
#include <gtest/gtest.h>

#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

TEST(TimeSync, RequestIsAnsweredOnTheAskingLinkOnly) {
  Gcs g;
  ExtraLink other(g.copter, 254, 191);
  g.run(1.0);
  other.drain();
  other.frames.clear();
  mavlink::Timesync ts;
  ts.tc1 = 0;
  ts.ts1 = 987654321;
  other.send(ts);
  g.keep_frames = true;
  g.step();
  other.drain();
  const auto r = other.received<mavlink::Timesync>();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].ts1, 987654321);
  EXPECT_EQ(r[0].tc1, g.now.count_ns());
  EXPECT_EQ(r[0].target_system, 254);
  EXPECT_EQ(r[0].target_component, 191);
  EXPECT_TRUE(g.received<mavlink::Timesync>().empty());
}

TEST(TimeSync, RepliesAreNotAnswered) {
  Gcs g;
  g.keep_frames = true;
  mavlink::Timesync ts;
  ts.tc1 = 5;
  ts.ts1 = 6;
  g.send(ts);
  g.run(0.1);
  EXPECT_TRUE(g.received<mavlink::Timesync>().empty());
}

}  // namespace
}  // namespace skyweave::autopilot
