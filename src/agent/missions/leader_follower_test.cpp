// The leader-follower mission flown on the real engine (skyweave::testing::MissionRun): a short route, a chain of
// followers that land when the leader does, and followers that fail when the network never brings the leader's
// beacons (they do not peek at the emulator's ground truth).
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "follow_geometry.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/testing/mission_test.hpp"

namespace skyweave::agent {
namespace {

using ::testing::HasSubstr;
using testing::MissionRun;

constexpr auto kLimit = std::chrono::seconds(150);

void add_chain(MissionRun& run, int mavs, const std::string& route) {
  run.vehicle(1).mission("leader-follower").param("route", route).param("hold_s", "2").param("altitude_m", "6");
  for (int id = 2; id <= mavs; ++id)
    run.vehicle(static_cast<MavId>(id)).mission("leader-follower").at(0, -10.0 * (id - 1)).param("altitude_m", "6")
        .param("lost_timeout_s", "3");
}

TEST(LeaderFollower, ChainFollowsTheRouteAndLandsAfterTheLeader) {
  MissionRun run;
  add_chain(run, 3, "0,0;0,30");
  const auto r = run.fly(kLimit);
  for (MavId id : {1, 2, 3}) {
    EXPECT_EQ(r.outcome(id), "completed") << "MAV " << id;
    EXPECT_FALSE(r.final_state(id).armed);
    // every MAV moved 30 m east with the route: the leader by its route, the others 10 m apart behind it
    EXPECT_NEAR(r.final_state(id).east_m, 30.0, 2.0) << "MAV " << id;
    EXPECT_NEAR(r.final_state(id).north_m, 0.0, 1.5) << "MAV " << id;
  }
  EXPECT_TRUE(r.has_event(1, "route_start"));
  EXPECT_TRUE(r.has_event(1, "route_end"));
  EXPECT_TRUE(r.has_event(2, "leader_landing"));
  EXPECT_TRUE(r.has_event(3, "leader_landing"));
  // landing runs down the chain: each follower lands after its leader started to
  EXPECT_LT(*r.first_event_s(1, "route_end"), *r.first_event_s(2, "leader_landing"));
  EXPECT_LT(*r.first_event_s(2, "leader_landing"), *r.first_event_s(3, "leader_landing"));
  // beacons: 30-byte broadcasts, several per second from each MAV
  const auto from1 = r.packets_from(1);
  ASSERT_FALSE(from1.empty());
  for (const auto& p : from1) EXPECT_EQ(p.size_bytes, follow::Beacon::kBytes);
  EXPECT_GT(from1.size() / 2.0 / r.sim_time_s(), 3.0);  // two receivers per broadcast, 5 Hz
}

TEST(LeaderFollower, FollowerFailsWhenTheNetworkNeverBringsTheLeader) {
  MissionRun run;
  run.network_setting("range_m", "5");  // the MAVs start 10 m apart: nothing is delivered
  add_chain(run, 2, "0,0;0,20");
  const auto r = run.fly(kLimit);
  EXPECT_EQ(r.outcome(1), "completed");
  EXPECT_EQ(r.outcome(2), "failed: leader MAV 1 lost");
  EXPECT_TRUE(r.has_event(2, "leader_lost"));
  EXPECT_FALSE(r.final_state(2).armed);
  EXPECT_NEAR(r.final_state(2).east_m, 0.0, 1.0);  // it never moved towards where the leader really was
}

TEST(LeaderFollower, RefusesBadParameters) {
  MissionRun one;
  one.vehicle(1).mission("leader-follower").param("route", "0,0");
  try {
    (void)one.fly(std::chrono::seconds(1));
    FAIL() << "a one-corner route was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("route"));
    EXPECT_THAT(e.what(), HasSubstr("at least two corners"));
  }
  MissionRun self;
  self.vehicle(2).mission("leader-follower").param("leader", "2");
  EXPECT_THROW((void)self.fly(std::chrono::seconds(1)), ConfigError);
}

}  // namespace
}  // namespace skyweave::agent
