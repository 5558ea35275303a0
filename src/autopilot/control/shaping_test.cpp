#include "control/shaping.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skyweave::autopilot {
namespace {

TEST(SqrtController, LinearNearTargetSqrtFarAway) {
  EXPECT_DOUBLE_EQ(sqrt_controller(0.1, 2.0, 4.0, 0.0), 0.2);
  // beyond a/p^2 = 1 m: sqrt(2 a (e - 0.5))
  EXPECT_NEAR(sqrt_controller(10.0, 2.0, 4.0, 0.0), std::sqrt(2 * 4.0 * 9.5), 1e-12);
  EXPECT_NEAR(sqrt_controller(-10.0, 2.0, 4.0, 0.0), -std::sqrt(2 * 4.0 * 9.5), 1e-12);
  // never overshoots in one step
  EXPECT_DOUBLE_EQ(sqrt_controller(0.001, 1000.0, 0.0, 0.0025), 0.4);
  EXPECT_NEAR(inv_sqrt_controller(sqrt_controller(10.0, 2.0, 4.0, 0.0), 2.0, 4.0), 10.0, 1e-9);
}

TEST(ShapePosVelAccel, ReachesTargetWithinLimitsWithoutOvershoot) {
  double pos = 0, vel = 0, acc = 0;
  const double dt = 0.0025, vmax = 2.5, amax = 1.0, jmax = 5.0;
  double peak_v = 0, peak_a = 0, max_pos = 0;
  for (int i = 0; i < 4000; ++i) {
    update_pos_vel_accel(pos, vel, acc, dt);
    shape_pos_vel_accel(5.0, 0.0, 0.0, pos, vel, acc, -1.5, vmax, -amax, amax, jmax, dt, false);
    peak_v = std::max(peak_v, vel);
    peak_a = std::max(peak_a, std::fabs(acc));
    max_pos = std::max(max_pos, pos);
  }
  EXPECT_NEAR(pos, 5.0, 1e-3);
  EXPECT_LE(peak_v, vmax + 1e-9);
  EXPECT_LE(peak_a, amax + 1e-9);
  EXPECT_LT(max_pos - 5.0, 0.02);
}

TEST(ShapePosVelAccel2D, StraightLineMove) {
  Vec2 pos = Vec2::Zero(), vel = Vec2::Zero(), acc = Vec2::Zero();
  const double dt = 0.0025;
  for (int i = 0; i < 4000; ++i) {
    update_pos_vel_accel(pos, vel, acc, dt);
    shape_pos_vel_accel(Vec2(0.0, 5.0), Vec2::Zero(), Vec2::Zero(), pos, vel, acc, 10.0, 2.5, 5.0, dt, false);
    EXPECT_LE(acc.norm(), 2.5 + 1e-9);
    EXPECT_NEAR(pos.x(), 0.0, 1e-12);
  }
  EXPECT_NEAR(pos.y(), 5.0, 1e-3);
}

TEST(LimitAccelBrakingFirst, WithinTheLimitTheAccelerationIsKeptBitForBit) {
  // the early exit: nothing to share out, so the vector comes back untouched (no along/cross rebuild)
  const Vec2 vel(1.3, -0.7);
  Vec2 accel(0.3, 0.1);
  const Vec2 before = accel;
  limit_accel_braking_first(vel, accel, 2.5);
  EXPECT_EQ(accel.x(), before.x());
  EXPECT_EQ(accel.y(), before.y());
  // exactly on the limit (3-4-5) is within it too
  accel = Vec2(1.5, 2.0);
  limit_accel_braking_first(vel, accel, 2.5);
  EXPECT_EQ(accel, Vec2(1.5, 2.0));
}

TEST(LimitAccelBrakingFirst, BeyondTheLimitBrakingComesFirst) {
  const Vec2 vel(2.0, 0.0);  // moving north
  // braking (south) 2 m/s^2 and 2 m/s^2 sideways with a 2.5 limit: braking kept, the cross part gets what is left
  Vec2 accel(-2.0, 2.0);
  limit_accel_braking_first(vel, accel, 2.5);
  EXPECT_NEAR(accel.norm(), 2.5, 1e-12);
  EXPECT_NEAR(accel.x(), -2.0, 1e-12);
  EXPECT_NEAR(accel.y(), 1.5, 1e-12);
  // speeding up (north) with the same parts: the cross part is kept, the along part gets what is left
  accel = Vec2(2.0, 2.0);
  limit_accel_braking_first(vel, accel, 2.5);
  EXPECT_NEAR(accel.norm(), 2.5, 1e-12);
  EXPECT_NEAR(accel.x(), 1.5, 1e-12);
  EXPECT_NEAR(accel.y(), 2.0, 1e-12);
  // at rest: a plain length limit
  accel = Vec2(3.0, 4.0);
  limit_accel_braking_first(Vec2::Zero(), accel, 2.5);
  EXPECT_NEAR(accel.x(), 1.5, 1e-12);
  EXPECT_NEAR(accel.y(), 2.0, 1e-12);
}

}  // namespace
}  // namespace skyweave::autopilot
