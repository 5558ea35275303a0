#include "follow_metrics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "skyweave/core/settings.hpp"

namespace skyweave::engine {
namespace {

using ::testing::HasSubstr;

TEST(DistanceStats, NearestRankPercentilesAndTheErrorFromTheGap) {
  std::vector<double> d;
  for (int i = 1; i <= 100; ++i) d.push_back(i * 0.1 + 9.0);  // 9.1 .. 19.0
  const DistanceStats s = distance_stats(d, 10.0);
  EXPECT_EQ(s.samples, 100u);
  EXPECT_NEAR(s.mean_m, 9.0 + 5.05, 1e-9);
  EXPECT_DOUBLE_EQ(s.min_m, 9.1);
  EXPECT_DOUBLE_EQ(s.p5_m, 9.5);
  EXPECT_DOUBLE_EQ(s.p95_m, 18.5);
  EXPECT_DOUBLE_EQ(s.max_m, 19.0);
  EXPECT_NEAR(s.p95_error_m, 8.5, 1e-9);  // |d - 10|: 0.0 .. 9.0, the 95th smallest is 8.5
  const DistanceStats none = distance_stats({}, 10.0);
  EXPECT_EQ(none.samples, 0u);
  EXPECT_EQ(none.p95_m, 0.0);
}

FollowMetricsConfig two_pairs() {
  FollowMetricsConfig c;
  c.pairs = {{2, 1}, {3, 2}};
  c.steady_mav = 1;
  c.settle_s = 1.0;
  c.gap_m = 10.0;
  return c;
}

TEST(FollowMetrics, KeepsOnlyTheSteadyWindow) {
  FollowMetrics m(two_pairs());
  // MAV 2 is 10 m behind MAV 1 in the window, 30 m outside it; MAV 3 always 12 m behind MAV 2
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;
    const bool steady = t >= 3.0 - 1e-9 && t <= 8.0 + 1e-9;
    m.sample(t, [&](MavId id) {
      if (id == 1) return Vec3(0, 0, 0);
      if (id == 2) return Vec3(0, steady ? -10.0 : -30.0, 0);
      return Vec3(0, (steady ? -10.0 : -30.0) - 12.0, 0);
    });
  }
  const auto j = m.summary({{"route_start", {2.0, 50.0}}, {"route_end", {8.0}}});
  EXPECT_DOUBLE_EQ(j["steady"]["start_s"].get<double>(), 3.0);  // first route_start + settle_s
  EXPECT_DOUBLE_EQ(j["steady"]["end_s"].get<double>(), 8.0);
  ASSERT_EQ(j["pairs"].size(), 2u);
  EXPECT_EQ(j["pairs"][0]["follower"], 2);
  EXPECT_EQ(j["pairs"][0]["leader"], 1);
  EXPECT_EQ(j["pairs"][0]["samples"], 51);
  EXPECT_DOUBLE_EQ(j["pairs"][0]["p95_m"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["pairs"][0]["p95_error_m"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["pairs"][1]["mean_m"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(j["pairs"][1]["p95_error_m"].get<double>(), 2.0);
}

TEST(FollowMetrics, NoWindowWithoutBothEvents) {
  FollowMetrics m(two_pairs());
  m.sample(1.0, [](MavId id) { return Vec3(0, -10.0 * id, 0); });
  const auto j = m.summary({{"route_start", {0.5}}});
  EXPECT_TRUE(j["steady"]["end_s"].is_null());
  EXPECT_EQ(j["pairs"][0]["samples"], 0);
}

std::string follow_error(const std::string& follow) {
  try {
    (void)parse_scenario("name: f\nvehicles:\n  - count: 3\nfollow: " + follow + "\n", "f.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(FollowConfig, ParsesAndChecksIds) {
  const auto sc = parse_scenario(
      "name: f\nvehicles:\n  - count: 3\nfollow:\n  pairs: [[2, 1], [3, 2]]\n  steady: {mav: 1, settle_s: 4}\n  gap_m: 10\n",
      "f.yaml");
  ASSERT_TRUE(sc.follow.has_value());
  ASSERT_EQ(sc.follow->pairs.size(), 2u);
  EXPECT_EQ(sc.follow->pairs[1].follower, 3);
  EXPECT_EQ(sc.follow->pairs[1].leader, 2);
  EXPECT_EQ(sc.follow->from_event, "route_start");
  EXPECT_EQ(sc.follow->to_event, "route_end");
  EXPECT_DOUBLE_EQ(sc.follow->settle_s, 4.0);
  EXPECT_EQ(sc.follow->gap_m, 10.0);
  EXPECT_THAT(follow_error("{pairs: [[2, 7]], steady: {mav: 1}}"), HasSubstr("field 'follow.pairs.0.1': no vehicle has id 7"));
  EXPECT_THAT(follow_error("{pairs: [[2, 2]], steady: {mav: 1}}"), HasSubstr("cannot follow itself"));
  EXPECT_THAT(follow_error("{pairs: [2, 1], steady: {mav: 1}}"), HasSubstr("expected [FOLLOWER, LEADER]"));
  EXPECT_THAT(follow_error("{pairs: [[2, 1]]}"), HasSubstr("field 'follow.steady': missing"));
  EXPECT_THAT(follow_error("{pairs: [[2, 1]], steady: {from_event: a}}"), HasSubstr("follow.steady.mav"));
  EXPECT_THAT(follow_error("{pairs: [[2, 1]], steady: {mav: 1}, gap: 3}"), HasSubstr("unknown field"));
}

}  // namespace
}  // namespace skyweave::engine
