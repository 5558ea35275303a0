#include "follow_geometry.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace skyweave::agent::follow {
namespace {

Beacon sample_beacon() {
  Beacon b;
  b.id = 3;
  b.seq = 70000;
  b.flags = Beacon::kFlagAirborne | Beacon::kFlagLanding;
  b.lat_deg = 43.0007551;
  b.lon_deg = -78.7760234;
  b.rel_alt_m = 10.125;
  b.velocity_ned_m_s = Vec3(1.23, -2.5, 0.07);
  b.age_ms = 42;
  return b;
}

TEST(Beacon, EncodesTheDocumentedLayout) {
  const std::vector<uint8_t> bytes = encode(sample_beacon());
  ASSERT_EQ(bytes.size(), Beacon::kBytes);
  EXPECT_EQ(bytes[0], 'L');
  EXPECT_EQ(bytes[1], 'F');
  EXPECT_EQ(bytes[2], 1);
  EXPECT_EQ(bytes[3], 3);                      // airborne | landing
  EXPECT_EQ(bytes[4] | (bytes[5] << 8), 3);    // sender id, little-endian
  EXPECT_EQ(bytes[6] | (bytes[7] << 8) | (bytes[8] << 16), 70000);
  const int32_t lat = static_cast<int32_t>(bytes[10] | (bytes[11] << 8) | (bytes[12] << 16) | (uint32_t(bytes[13]) << 24));
  EXPECT_EQ(lat, 430007551);                   // degE7 as in GLOBAL_POSITION_INT
  const int16_t ve = static_cast<int16_t>(bytes[24] | (bytes[25] << 8));
  EXPECT_EQ(ve, -250);                         // cm/s
  EXPECT_EQ(bytes[28], 42);
}

TEST(Beacon, RoundTripsAtTheWireResolution) {
  const auto b = decode(encode(sample_beacon()));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->id, 3);
  EXPECT_EQ(b->seq, 70000u);
  EXPECT_TRUE(b->landing());
  EXPECT_NEAR(b->lat_deg, 43.0007551, 1e-9);
  EXPECT_NEAR(b->lon_deg, -78.7760234, 1e-9);
  EXPECT_NEAR(b->rel_alt_m, 10.125, 1e-9);
  EXPECT_NEAR(b->velocity_ned_m_s.x(), 1.23, 1e-9);
  EXPECT_NEAR(b->velocity_ned_m_s.y(), -2.5, 1e-9);
  EXPECT_EQ(b->age_ms, 42);
}

TEST(Beacon, RefusesOtherTraffic) {
  std::vector<uint8_t> bytes = encode(sample_beacon());
  EXPECT_FALSE(decode(std::span<const uint8_t>(bytes).first(29)).has_value());
  bytes.push_back(0);
  EXPECT_FALSE(decode(bytes).has_value());
  bytes.pop_back();
  bytes[2] = 2;
  EXPECT_FALSE(decode(bytes).has_value());  // another version
  bytes[2] = 1;
  bytes[0] = 'X';
  EXPECT_FALSE(decode(bytes).has_value());
  const std::string hello = "hello";
  EXPECT_FALSE(decode(std::span(reinterpret_cast<const uint8_t*>(hello.data()), hello.size())).has_value());
  bytes[0] = 'L';
  bytes[13] = 0x7F;  // latitude beyond 90 degrees
  EXPECT_FALSE(decode(bytes).has_value());
}

TEST(Beacon, SaturatesInsteadOfWrapping) {
  Beacon b = sample_beacon();
  b.velocity_ned_m_s = Vec3(500.0, -500.0, NAN);
  const auto d = decode(encode(b));
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->velocity_ned_m_s.x(), 327.67, 1e-9);
  EXPECT_NEAR(d->velocity_ned_m_s.y(), -327.68, 1e-9);
  EXPECT_EQ(d->velocity_ned_m_s.z(), 0.0);
}

TEST(FollowPoint, IsGapBehindAlongTheLeadersVelocity) {
  const FollowPoint f = follow_point(Vec3(10, 20, -5), Vec3(0, 3, 0), 10.0, std::nullopt, Vec3(0, 0, 0));
  EXPECT_NEAR(f.position_ned_m.x(), 10.0, 1e-12);
  EXPECT_NEAR(f.position_ned_m.y(), 10.0, 1e-12);
  EXPECT_EQ(f.position_ned_m.z(), 0.0);  // horizontal only: the follower keeps its own altitude
  const FollowPoint diag = follow_point(Vec3(0, 0, 0), Vec3(3, 4, 1), 5.0, std::nullopt, Vec3(0, 0, 0));
  EXPECT_NEAR(diag.position_ned_m.x(), -3.0, 1e-12);
  EXPECT_NEAR(diag.position_ned_m.y(), -4.0, 1e-12);
}

TEST(FollowPoint, SlowLeaderKeepsTheLastHeadingOrTheFollowersBearing) {
  const FollowPoint kept = follow_point(Vec3(0, 0, 0), Vec3(0.1, 0, 0), 10.0, Vec3(0, 1, 0), Vec3(50, 50, 0));
  EXPECT_NEAR(kept.position_ned_m.y(), -10.0, 1e-12);
  EXPECT_NEAR(kept.position_ned_m.x(), 0.0, 1e-12);
  // no heading yet: stay on the line from the leader to where the follower is, gap_m from the leader
  const FollowPoint bearing = follow_point(Vec3(0, 0, 0), Vec3::Zero(), 10.0, std::nullopt, Vec3(0, -30, 0));
  EXPECT_NEAR(bearing.position_ned_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(bearing.position_ned_m.y(), -10.0, 1e-12);
}

TEST(LeaderTrack, HeadingModeExtrapolatesAStraightFlight) {
  LeaderTrack t(10.0, 8.0, LeaderTrack::Mode::Heading);
  EXPECT_FALSE(t.has_fix());
  ASSERT_TRUE(t.add(Vec3(0, 0, 0), Vec3(0, 2, 0), 1, 10.0, Vec3(0, -10, 0)));
  ASSERT_TRUE(t.add(Vec3(0, 0.4, 0), Vec3(0, 2, 0), 2, 10.2, Vec3(0, -10, 0)));
  EXPECT_FALSE(t.add(Vec3(0, 0.2, 0), Vec3(0, 2, 0), 1, 10.1, Vec3(0, -10, 0)));  // late, reordered
  const FollowPoint p = t.target(10.5);
  EXPECT_NEAR(p.position_ned_m.y(), 0.4 + 0.6 - 10.0, 1e-9);
  EXPECT_NEAR(t.target_velocity_ned_m_s(10.5).y(), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.last_fix_s(), 10.2);
}

TEST(LeaderTrack, HeadingModePointSweepsFasterThanTheLeaderOnATurn) {
  // leader on a circle of radius 10 m at 2 m/s (0.2 rad/s): the point 10 m behind along its velocity moves on a
  // circle of radius sqrt(10^2 + 10^2), i.e. at 2 * sqrt(2) m/s
  const double r = 10.0, w = 0.2;
  LeaderTrack t(10.0, 8.0, LeaderTrack::Mode::Heading);
  for (int k = 0; k <= 10; ++k) {
    const double a = w * 0.2 * k;
    t.add(Vec3(r * std::cos(a), r * std::sin(a), 0), Vec3(-r * w * std::sin(a), r * w * std::cos(a), 0),
          static_cast<uint32_t>(k), 0.2 * k, Vec3::Zero());
  }
  EXPECT_NEAR(t.target_velocity_ned_m_s(2.0).norm(), 2.0 * std::sqrt(2.0), 0.01);
  LeaderTrack capped(10.0, 1.0, LeaderTrack::Mode::Heading);
  capped.add(Vec3(0, 0, 0), Vec3(0, 2, 0), 1, 0.0, Vec3::Zero());
  capped.add(Vec3(0, 0, 0), Vec3(2, 0, 0), 2, 0.2, Vec3::Zero());  // heading snaps: the point jumps 14 m
  EXPECT_NEAR(capped.target_velocity_ned_m_s(0.2).norm(), 1.0, 1e-9);
}

/// Feeds a leader flying east at 2 m/s from (0, 0) for `seconds`, beacons at 5 Hz.
void fly_east(LeaderTrack& t, double seconds, uint32_t& seq, double& time_s, Vec3& at) {
  for (double s = 0; s < seconds - 1e-9; s += 0.2) {
    t.add(at, Vec3(0, 2, 0), seq++, time_s, Vec3(0, -10, 0));
    at += Vec3(0, 0.4, 0);
    time_s += 0.2;
  }
}

TEST(LeaderTrack, PathModeIsGapBehindAlongTheTrail) {
  LeaderTrack t(10.0, 8.0);
  uint32_t seq = 0;
  double time_s = 0;
  Vec3 at(0, 0, 0);
  // hovering: the point stays on the line from the leader to the follower, gap_m from the leader
  for (int k = 0; k < 5; ++k) t.add(Vec3(0.01 * (k % 2), 0, 0), Vec3(0.02, 0, 0), seq++, time_s += 0.2, Vec3(0, -25, 0));
  EXPECT_NEAR((t.target(time_s).position_ned_m - Vec3(0, -10, 0)).norm(), 0.0, 0.02);
  // 3 s east (6 m of trail): the point continues the trail's line behind its start
  fly_east(t, 3.0, seq, time_s, at);
  const double now_s = time_s - 0.1;  // 0.1 s after the last fix: extrapolated 0.2 m further
  EXPECT_NEAR(t.target(now_s).position_ned_m.y(), at.y() - 0.4 + 0.2 - 10.0, 1e-6);
  EXPECT_NEAR(t.target(now_s).position_ned_m.x(), 0.0, 1e-6);
  EXPECT_NEAR((t.target_velocity_ned_m_s(now_s) - Vec3(0, 2, 0)).norm(), 0.0, 1e-9);
}

TEST(LeaderTrack, PathModeTurnsWhereTheLeaderTurned) {
  LeaderTrack t(10.0, 8.0);
  uint32_t seq = 0;
  double time_s = 0;
  // 5 m/s, a beacon each metre: east to (0, 40), then south to (-4, 40)
  for (int y = 0; y <= 40; ++y, time_s += 0.2) t.add(Vec3(0, y, 0), Vec3(0, 5, 0), seq++, time_s, Vec3(0, -10, 0));
  for (int x = 1; x <= 4; ++x, time_s += 0.2) t.add(Vec3(-x, 40, 0), Vec3(-5, 0, 0), seq++, time_s, Vec3::Zero());
  // 4 m back to the corner, then 6 m back along the eastward leg: not 10 m north of the leader
  const double now_s = time_s - 0.2;  // at the last fix
  const FollowPoint p = t.target(now_s);
  EXPECT_NEAR((p.position_ned_m - Vec3(0, 34, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((p.heading - Vec3(0, 1, 0)).norm(), 0.0, 1e-9);  // the point still moves east there
  EXPECT_NEAR((t.target_velocity_ned_m_s(now_s) - Vec3(0, 5, 0)).norm(), 0.0, 1e-9);
  // the leader flies on south: the point reaches the corner after 4 more metres and then turns south too
  for (int x = 5; x <= 12; ++x, time_s += 0.2) t.add(Vec3(-x, 40, 0), Vec3(-5, 0, 0), seq++, time_s, Vec3::Zero());
  const FollowPoint q = t.target(time_s - 0.2);
  EXPECT_NEAR((q.position_ned_m - Vec3(-2, 40, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((q.heading - Vec3(-1, 0, 0)).norm(), 0.0, 1e-9);
}

TEST(Route, RoundsCornersWithTheTurnRadius) {
  const Route r({Vec3(0, 0, 0), Vec3(0, 60, 0), Vec3(-40, 60, 0)}, 10.0, 0.05);
  // two legs of 60 and 40 m; the 90 degree corner trims 10 m from each and adds a quarter circle
  EXPECT_NEAR(r.length_m(), 100.0 - 20.0 + 10.0 * M_PI / 2.0, 0.01);
  EXPECT_NEAR((r.position(0.0) - Vec3(0, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.position(r.length_m()) - Vec3(-40, 60, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.position(25.0) - Vec3(0, 25, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.tangent(25.0) - Vec3(0, 1, 0)).norm(), 0.0, 1e-9);
  // halfway round the arc (centre at (-10, 50)): 45 degrees, radius 10 from the centre, heading south-east
  const double mid = 50.0 + 10.0 * M_PI / 4.0;
  EXPECT_NEAR((r.position(mid) - Vec3(-10, 50, 0)).norm(), 10.0, 0.01);
  EXPECT_NEAR(r.tangent(mid).x(), -std::sqrt(0.5), 0.01);
  EXPECT_NEAR(r.tangent(mid).y(), std::sqrt(0.5), 0.01);
  EXPECT_NEAR((r.tangent(r.length_m() - 1.0) - Vec3(-1, 0, 0)).norm(), 0.0, 1e-9);
  // past either end the route holds its end points
  EXPECT_NEAR((r.position(1e6) - Vec3(-40, 60, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.position(-5.0) - Vec3(0, 0, 0)).norm(), 0.0, 1e-9);
}

TEST(Route, ShrinksTheRadiusOnShortLegsAndTurnsBothWays) {
  const Route r({Vec3(0, 0, 0), Vec3(0, 4, 0), Vec3(4, 4, 0), Vec3(4, 8, 0)}, 10.0, 0.05);
  // each arc may use half a 4 m leg: radius 2 m, so the path stays inside the corners' box
  for (double s = 0.0; s <= r.length_m(); s += 0.1) {
    const Vec3 p = r.position(s);
    EXPECT_GE(p.x(), -1e-9);
    EXPECT_LE(p.x(), 4.0 + 1e-9);
  }
  EXPECT_NEAR(r.length_m(), 12.0 - 4.0 * 2.0 + 2.0 * (2.0 * M_PI / 2.0), 0.01);  // two quarter circles of 2 m
  const Route straight({Vec3(0, 0, 0), Vec3(0, 5, 0), Vec3(0, 5, 0), Vec3(0, 10, 0)}, 10.0);
  EXPECT_NEAR(straight.length_m(), 10.0, 1e-9);  // repeated and collinear corners add nothing
}

TEST(Route, ProgressAcceleratesCruisesAndBrakes) {
  // 100 m at 2 m/s, 0.5 m/s^2: 4 s (4 m) up, 92 m at 2 m/s (46 s), 4 s down: 54 s
  EXPECT_DOUBLE_EQ(route_progress(0.0, 100, 2, 0.5).speed_m_s, 0.0);
  EXPECT_DOUBLE_EQ(route_progress(2.0, 100, 2, 0.5).s_m, 1.0);
  EXPECT_DOUBLE_EQ(route_progress(2.0, 100, 2, 0.5).speed_m_s, 1.0);
  EXPECT_DOUBLE_EQ(route_progress(10.0, 100, 2, 0.5).s_m, 4.0 + 12.0);
  EXPECT_DOUBLE_EQ(route_progress(10.0, 100, 2, 0.5).speed_m_s, 2.0);
  EXPECT_DOUBLE_EQ(route_progress(52.0, 100, 2, 0.5).s_m, 99.0);
  EXPECT_DOUBLE_EQ(route_progress(52.0, 100, 2, 0.5).speed_m_s, 1.0);
  EXPECT_FALSE(route_progress(53.9, 100, 2, 0.5).done);
  EXPECT_TRUE(route_progress(54.0, 100, 2, 0.5).done);
  EXPECT_DOUBLE_EQ(route_progress(60.0, 100, 2, 0.5).s_m, 100.0);
  // 4 m is too short to reach 2 m/s: up to sqrt(2) m/s over the first 2 m (2.83 s), then down
  EXPECT_DOUBLE_EQ(route_progress(2.0, 4, 2, 0.5).speed_m_s, 1.0);
  EXPECT_DOUBLE_EQ(route_progress(2.0, 4, 2, 0.5).s_m, 1.0);
  EXPECT_NEAR(route_progress(2.0 * std::sqrt(2.0), 4, 2, 0.5).s_m, 2.0, 1e-12);
  EXPECT_NEAR(route_progress(2.0 * std::sqrt(2.0), 4, 2, 0.5).speed_m_s, std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(route_progress(5.6, 4, 2, 0.5).done);
  EXPECT_TRUE(route_progress(5.7, 4, 2, 0.5).done);
}

TEST(Route, ParsesCornersAndExplainsBadText) {
  std::string why;
  const auto ok = parse_route(" 0,0; 10.5 ,-3", why);
  ASSERT_TRUE(ok.has_value()) << why;
  ASSERT_EQ(ok->size(), 2u);
  EXPECT_DOUBLE_EQ((*ok)[1].x(), 10.5);
  EXPECT_DOUBLE_EQ((*ok)[1].y(), -3.0);
  EXPECT_FALSE(parse_route("0,0", why).has_value());
  EXPECT_NE(why.find("at least two"), std::string::npos);
  EXPECT_FALSE(parse_route("0,0;10", why).has_value());
  EXPECT_NE(why.find("'10'"), std::string::npos);
  EXPECT_FALSE(parse_route("0,0;x,3", why).has_value());
  EXPECT_FALSE(parse_route("0,0;1e999,3", why).has_value());
  EXPECT_FALSE(parse_route("0,0;0.1,0.1", why).has_value());
  EXPECT_NE(why.find("shorter"), std::string::npos);
}

}  // namespace
}  // namespace skyweave::agent::follow
