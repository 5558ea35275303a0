// Mode behaviour over MAVLink: RTL phases and timing, LOITER / ALT_HOLD / STABILIZE / POSHOLD with RC overrides,
// BRAKE, CIRCLE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <cstdio>

#include "copter_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;
using Vec2 = Eigen::Vector2d;

TEST(Modes, RtlClimbsReturnsLoitersLandsDisarms) {
  Gcs g;
  g.take_off_guided(5.0f);
  g.go_to_relative(20.0, 0.0, 5.0f);
  g.run(12.0);
  ASSERT_NEAR(g.pos().x(), 20.0, 0.5);
  const SimTime rtl_at = g.now;
  ASSERT_EQ(g.command(20), kAccepted);  // NAV_RETURN_TO_LAUNCH
  EXPECT_EQ(g.copter.truth().mode_name, "RTL");
  // climb first: 20 m from home, RTL_ALT 15 m is inside the cone (20 x 3)
  double max_alt = 0;
  const double climbed = g.run_until([&] {
    max_alt = std::max(max_alt, -g.pos().z());
    return -g.pos().z() > 14.5;
  }, 20.0);
  ASSERT_GT(climbed, 0.0);
  EXPECT_NEAR(g.pos().x(), 20.0, 0.5);  // still above the climb point
  const double back = g.run_until([&] { return g.pos().head<2>().norm() < 0.5; }, 30.0);
  ASSERT_GT(back, 0.0);
  EXPECT_NEAR(-g.pos().z(), 15.0, 0.3);
  // loiter RTL_LOIT_TIME 5 s before descending
  const SimTime home_at = g.now;
  const double descent = g.run_until([&] { return -g.pos().z() < 14.5; }, 20.0);
  ASSERT_GT(descent, 0.0);
  EXPECT_GT((g.now - home_at).seconds(), 4.5);
  const double landed = g.run_until([&] { return !g.copter.truth().armed; }, 60.0);
  ASSERT_GT(landed, 0.0);
  EXPECT_LT(g.pos().head<2>().norm(), 0.5);
  std::printf("RTL from 20 m at 5 m: climb %.1f s, return %.1f s, total to disarm %.1f s\n", climbed, back,
              (g.now - rtl_at).seconds());
  // 15 m descent: 5 m at 1.5 m/s (above LAND_ALT_LOW) + 10 m at 0.5 m/s, plus 5 s loiter
  EXPECT_NEAR((g.now - home_at).seconds(), 5.0 + 5.0 / 1.5 + 10.0 / 0.5 + 3.0, 3.0);
}

TEST(Modes, RtlConeLimitsClimbNearHome) {
  Gcs g;
  g.take_off_guided(5.0f);
  g.go_to_relative(2.0, 0.0, 5.0f);
  g.run(6.0);
  ASSERT_EQ(g.set_mode(6), kAccepted);
  double max_alt = 0;
  g.run_until([&] {
    max_alt = std::max(max_alt, -g.pos().z());
    return !g.copter.truth().armed;
  }, 60.0);
  // 2 m from home x slope 3 = 6 m, at least current + 2.5 m = 7.5 m: far below RTL_ALT 15 m
  EXPECT_NEAR(max_alt, 7.5, 0.3);
}

TEST(Modes, LoiterHoldsAndFollowsSticks) {
  Gcs g;
  g.take_off_guided(5.0f);
  ASSERT_EQ(g.set_mode(5), kAccepted);
  g.run(5.0);
  const Vec3 start = g.pos();
  EXPECT_LT((g.pos() - start).norm(), 0.1);
  // pitch forward (low PWM on channel 2 = nose down), throttle mid
  for (int i = 0; i < 40; ++i) {
    g.rc(1500, 1100, 1500, 1500);
    g.run(0.1);
  }
  EXPECT_GT(g.pos().x() - start.x(), 5.0);  // flew north (heading 0)
  EXPECT_NEAR(-g.pos().z(), 5.0, 0.3);
  g.rc(1500, 1500, 1500, 1500);
  g.run(9.0);
  const Vec3 stopped = g.pos();
  g.run(2.0);
  EXPECT_LT((g.pos() - stopped).norm(), 0.1);  // holds after braking
  // climb with the throttle stick
  for (int i = 0; i < 20; ++i) {
    g.rc(1500, 1500, 1900, 1500);
    g.run(0.1);
  }
  EXPECT_GT(-g.pos().z(), 7.5);
}

TEST(Modes, AltHoldArmTakeoffWithThrottleStick) {
  Gcs g;
  ASSERT_EQ(g.set_mode(2), kAccepted);
  g.rc(1500, 1500, 1100, 1500);
  g.step();
  ASSERT_EQ(g.arm(), kAccepted);
  for (int i = 0; i < 50; ++i) {
    g.rc(1500, 1500, 1800, 1500);
    g.run(0.1);
  }
  EXPECT_GT(-g.pos().z(), 2.0);
  // mid stick holds the altitude
  for (int i = 0; i < 30; ++i) {
    g.rc(1500, 1500, 1500, 1500);
    g.run(0.1);
  }
  const double alt = -g.pos().z();
  for (int i = 0; i < 30; ++i) {
    g.rc(1500, 1500, 1500, 1500);
    g.run(0.1);
  }
  EXPECT_NEAR(-g.pos().z(), alt, 0.1);
  // ALT_HOLD refuses NAV_TAKEOFF unless the pilot navigates (param3 != 0) — and it is flying anyway
  EXPECT_EQ(g.takeoff(10.0f), kFailed);
}

TEST(Modes, StabilizeManualFlight) {
  Gcs g;
  g.rc(1500, 1500, 1100, 1500);
  g.step();
  ASSERT_EQ(g.arm(), kAccepted);  // STABILIZE is armable
  g.run(1.0);
  EXPECT_FALSE(g.copter.truth().airborne);
  for (int i = 0; i < 30; ++i) {
    g.rc(1500, 1500, 1700, 1500);  // above hover
    g.run(0.1);
  }
  EXPECT_TRUE(g.copter.truth().airborne);
  EXPECT_GT(-g.pos().z(), 1.0);
  // roll right with the stick
  for (int i = 0; i < 5; ++i) {
    g.rc(1700, 1500, 1500, 1500);
    g.run(0.1);
  }
  EXPECT_GT(g.copter.truth().roll_rad, 0.1);
}

TEST(Modes, ArmThrottleTooHighInStabilize) {
  Gcs g;
  g.rc(1500, 1500, 1600, 1500);
  g.step();
  EXPECT_EQ(g.arm(), kFailed);
  EXPECT_TRUE(g.has_text("Arm: Throttle too high"));
}

TEST(Modes, BrakeStopsQuickly) {
  Gcs g;
  g.take_off_guided(5.0f);
  g.go_to_relative(60.0, 0.0, 5.0f);
  g.run(6.0);
  const double speed = g.copter.truth().velocity_ned_m_s.norm();
  ASSERT_GT(speed, 5.0);
  ASSERT_EQ(g.set_mode(17), kAccepted);
  const double x0 = g.pos().x();
  const double stop = g.run_until([&] { return g.copter.truth().velocity_ned_m_s.norm() < 0.2; }, 10.0);
  ASSERT_GT(stop, 0.0);
  // jerk-limited (5 m/s^3) reversal from full forward lean, then 30 deg of braking lean
  EXPECT_LT(stop, 7.0);
  EXPECT_LT(g.pos().x() - x0, 40.0);
  EXPECT_EQ(g.arm(), kAccepted);  // already armed
  EXPECT_EQ(g.takeoff(20.0f), kFailed);  // BRAKE has no takeoff (and it is flying)
}

// CIRCLE: centre CIRCLE_RADIUS ahead, clockwise at CIRCLE_RATE, nose to the centre, altitude held.
TEST(Modes, CircleOrbitsAPointAheadClockwise) {
  constexpr double kPi = 3.14159265358979323846;
  Gcs g;
  g.take_off_guided(5.0f);
  g.run(2.0);
  const Vec3 start = g.pos();
  ASSERT_NEAR(g.copter.truth().yaw_rad, 0.0, 0.05);  // facing north
  ASSERT_EQ(g.set_mode(7), kAccepted);
  EXPECT_EQ(g.copter.truth().mode_name, "CIRCLE");
  const Vec2 center(start.x() + 10.0, start.y());  // CIRCLE_RADIUS 1000 cm ahead
  g.run(6.0);                                    // ramp up to 20 deg/s (3.5 m/s on 10 m)
  auto bearing = [&] { return std::atan2(g.pos().y() - center.y(), g.pos().x() - center.x()); };
  double turned = 0.0, last = bearing();
  for (int i = 0; i < 90; ++i) {  // 9 s: half a revolution
    g.run(0.1);
    const Vec2 d(g.pos().x() - center.x(), g.pos().y() - center.y());
    EXPECT_NEAR(d.norm(), 10.0, 0.6);
    EXPECT_NEAR(-g.pos().z(), 5.0, 0.3);
    const double b = bearing();
    turned += std::remainder(b - last, 2.0 * kPi);
    last = b;
    // nose to the centre: heading = bearing from the centre + 180 deg
    EXPECT_LT(std::fabs(std::remainder(g.copter.truth().yaw_rad - (b + kPi), 2.0 * kPi)), 0.2);
  }
  EXPECT_NEAR(turned * 180.0 / kPi, 180.0, 12.0);  // clockwise (bearing increases) at 20 deg/s

  // a negative rate turns the other way; radius 0 turns in place
  g.set_param("CIRCLE_RATE", -30.0f);
  g.run(4.0);
  last = bearing();
  turned = 0.0;
  for (int i = 0; i < 30; ++i) {
    g.run(0.1);
    turned += std::remainder(bearing() - last, 2.0 * kPi);
    last = bearing();
  }
  EXPECT_LT(turned, -0.5);
  EXPECT_EQ(g.takeoff(20.0f), kFailed);  // no takeoff in CIRCLE
}

TEST(Modes, CircleWithZeroRadiusTurnsInPlace) {
  constexpr double kPi = 3.14159265358979323846;
  Gcs g;
  g.take_off_guided(5.0f);
  g.run(2.0);
  g.set_param("CIRCLE_RADIUS", 0.0f);
  const Vec3 start = g.pos();
  ASSERT_EQ(g.set_mode(7), kAccepted);
  g.run(8.0);
  EXPECT_LT((g.pos() - start).head<2>().norm(), 0.5);
  const double yaw0 = g.copter.truth().yaw_rad;
  g.run(2.0);
  const double turned = std::remainder(g.copter.truth().yaw_rad - yaw0, 2.0 * kPi);
  EXPECT_NEAR(turned * 180.0 / kPi, 40.0, 4.0);  // 20 deg/s
}

// POSHOLD: sticks fly lean angles; released, the vehicle brakes and then holds where it stopped.
TEST(Modes, PosHoldFliesLeanAnglesThenBrakesAndHolds) {
  Gcs g;
  g.take_off_guided(5.0f);
  ASSERT_EQ(g.set_mode(16), kAccepted);
  EXPECT_EQ(g.copter.truth().mode_name, "POSHOLD");
  g.run(3.0);
  const Vec3 start = g.pos();
  EXPECT_LT((g.pos() - start).norm(), 0.1);  // holds without sticks
  for (int i = 0; i < 30; ++i) {             // pitch forward for 3 s
    g.rc(1500, 1100, 1500, 1500);
    g.run(0.1);
  }
  const double speed = g.copter.truth().velocity_ned_m_s.head<2>().norm();
  EXPECT_GT(speed, 3.0);
  EXPECT_GT(g.pos().x() - start.x(), 4.0);
  g.rc(1500, 1500, 1500, 1500);
  const double stop = g.run_until([&] { return g.copter.truth().velocity_ned_m_s.head<2>().norm() < 0.3; }, 10.0);
  ASSERT_GT(stop, 0.0);
  EXPECT_LT(stop, 8.0);
  g.run(4.0);
  const Vec3 held = g.pos();
  g.run(4.0);
  EXPECT_LT((g.pos() - held).norm(), 0.3);  // holds after braking
  EXPECT_NEAR(-g.pos().z(), 5.0, 0.4);
}

// GUIDED sets the WPNAV limits every loop only when something they come from has changed (Mode::keep_wpnav_limits):
// a PARAM_SET and a DO_CHANGE_SPEED while it holds position, and a LAND interlude that sets its own vertical limits,
// all reach the next move
TEST(Modes, GuidedPicksUpSpeedChangesWhileHolding) {
  Gcs g;
  g.take_off_guided(5.0f);
  const auto peak_speed_of_move = [&](double north_m, double alt_m, double seconds) {
    g.go_to_relative(north_m, 0.0, static_cast<float>(alt_m));
    double peak_xy = 0.0, peak_down = 0.0;
    g.run_until([&] {
      const Vec3& v = g.copter.truth().velocity_ned_m_s;
      peak_xy = std::max(peak_xy, v.head<2>().norm());
      peak_down = std::max(peak_down, v.z());
      return false;
    }, seconds);
    return std::pair{peak_xy, peak_down};
  };
  g.set_param("WPNAV_SPEED", 300.0f);  // 3 m/s while holding
  g.run(1.0);
  auto [xy, down] = peak_speed_of_move(30.0, 5.0, 20.0);
  EXPECT_NEAR(xy, 3.0, 0.15);
  ASSERT_EQ(g.command(178, 1.0f, 1.5f), kAccepted);  // DO_CHANGE_SPEED ground 1.5 m/s while holding
  g.run(1.0);
  std::tie(xy, down) = peak_speed_of_move(10.0, 5.0, 20.0);
  EXPECT_NEAR(xy, 1.5, 0.1);
  // LAND sets its own descent limit (at least LAND_SPEED 0.5 m/s); back in GUIDED, WPNAV_SPEED_DN (0.3 m/s) holds again
  g.set_param("WPNAV_SPEED_DN", 30.0f);
  ASSERT_EQ(g.set_mode(9), kAccepted);
  g.run(0.5);
  ASSERT_EQ(g.set_mode(4), kAccepted);
  g.run(3.0);
  std::tie(xy, down) = peak_speed_of_move(10.0, 2.0, 10.0);
  EXPECT_LT(down, 0.36);
  EXPECT_GT(down, 0.25);
}

TEST(Modes, NotArmableModes) {
  for (uint32_t mode : {6u, 7u, 9u, 17u}) {
    Gcs g;
    ASSERT_EQ(g.set_mode(mode), kAccepted);
    EXPECT_EQ(g.arm(), kFailed) << mode;
  }
  Gcs g;
  ASSERT_EQ(g.set_mode(5), kAccepted);
  EXPECT_EQ(g.arm(), kAccepted);
  EXPECT_EQ(g.takeoff(5.0f), kAccepted);  // LOITER supports NAV_TAKEOFF
  g.run(10.0);
  EXPECT_NEAR(-g.pos().z(), 5.0, 0.3);
  Gcs h;
  ASSERT_EQ(h.set_mode(16), kAccepted);
  EXPECT_EQ(h.arm(), kAccepted);  // POSHOLD is armable, with NAV_TAKEOFF
  EXPECT_EQ(h.takeoff(5.0f), kAccepted);
  h.run(10.0);
  EXPECT_NEAR(-h.pos().z(), 5.0, 0.3);
}

}  // namespace
}  // namespace skyweave::autopilot
