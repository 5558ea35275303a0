// Attitude controller (AC_AttitudeControl_Multi shape): shaped Euler targets, ANGLE_MAX, ATC_SLEW_YAW, yaw wrap,
// rate-loop output direction and bounds, integrator freeze on motor limits, angle boost.
#include "control/attitude_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.0025;  // 400 Hz
constexpr int kSteps1s = 400;

QuadState level_state(double yaw_rad = 0.0) {
  QuadState s;
  s.attitude = quaternion_from_euler(0.0, 0.0, yaw_rad);
  return s;
}

TEST(AttitudeController, ResetTakesTheCurrentAttitude) {
  AttitudeController a;
  QuadState s;
  s.attitude = quaternion_from_euler(0.1, -0.2, 1.0);
  a.reset_to(s);
  EXPECT_NEAR(a.target_roll_rad(), 0.1, 1e-12);
  EXPECT_NEAR(a.target_pitch_rad(), -0.2, 1e-12);
  EXPECT_NEAR(a.target_yaw_rad(), 1.0, 1e-12);
}

TEST(AttitudeController, RollStepIsShapedMonotonicallyToTheTarget) {
  AttitudeController a;
  a.reset_to(level_state());
  const double target = 0.2;
  double prev = 0.0, max_rate = 0.0;
  for (int i = 0; i < kSteps1s; ++i) {
    a.input_euler_angle_roll_pitch_yaw(target, 0.0, 0.0, true, kDt);
    EXPECT_GE(a.target_roll_rad(), prev - 1e-12);
    EXPECT_LE(a.target_roll_rad(), target + 1e-9);
    max_rate = std::max(max_rate, (a.target_roll_rad() - prev) / kDt);
    prev = a.target_roll_rad();
  }
  // ATC_INPUT_TC 0.15 s: well settled after a second, and never instantaneous
  EXPECT_NEAR(a.target_roll_rad(), target, 1e-3);
  EXPECT_LT(max_rate, target / 0.15 + 1e-9);
  EXPECT_NEAR(a.target_pitch_rad(), 0.0, 1e-12);
}

TEST(AttitudeController, LeanTargetsAreHeldToAngleMax) {
  AttitudeController a;
  a.reset_to(level_state());
  const double lim = a.params().angle_max_rad;
  double peak_roll = 0.0, peak_pitch = 0.0;
  for (int i = 0; i < 3 * kSteps1s; ++i) {
    a.input_euler_angle_roll_pitch_yaw(1.2, -1.2, 0.0, true, kDt);
    peak_roll = std::max(peak_roll, a.target_roll_rad());
    peak_pitch = std::min(peak_pitch, a.target_pitch_rad());
  }
  EXPECT_LE(peak_roll, lim + 1e-9);
  EXPECT_GE(peak_pitch, -lim - 1e-9);
  EXPECT_NEAR(a.target_roll_rad(), lim, 1e-3);
  EXPECT_NEAR(a.target_pitch_rad(), -lim, 1e-3);
}

TEST(AttitudeController, HeadingIsSlewedAtAtcSlewYaw) {
  AttitudeController a;
  a.reset_to(level_state());
  const double slew = a.params().slew_yaw_rad_s;
  double prev = 0.0;
  for (int i = 0; i < kSteps1s; ++i) {
    a.input_euler_angle_roll_pitch_yaw(0.0, 0.0, 2.0, true, kDt);
    EXPECT_LE(a.target_yaw_rad() - prev, slew * kDt + 1e-12);
    prev = a.target_yaw_rad();
  }
  // one second at no more than 60 deg/s: far from 2 rad yet
  EXPECT_LE(a.target_yaw_rad(), slew + 1e-9);
  EXPECT_GT(a.target_yaw_rad(), 0.5 * slew);
}

TEST(AttitudeController, HeadingTakesTheShortWayAcrossPi) {
  AttitudeController a;
  a.reset_to(level_state(3.0));
  // -3.0 rad is 0.28 rad away through +-pi (counter-clockwise through 3.14), not 6 rad back
  for (int i = 0; i < 2 * kSteps1s; ++i) {
    a.input_euler_angle_roll_pitch_yaw(0.0, 0.0, -3.0, true, kDt);
    EXPECT_LE(std::fabs(a.target_yaw_rad()), kPi);
    EXPECT_TRUE(a.target_yaw_rad() >= 3.0 - 1e-9 || a.target_yaw_rad() <= -3.0 + 1e-9) << a.target_yaw_rad();
  }
  EXPECT_NEAR(a.target_yaw_rad(), -3.0, 1e-3);
}

TEST(AttitudeController, YawRateInputTurnsAtThatRate) {
  AttitudeController a;
  a.reset_to(level_state());
  for (int i = 0; i < kSteps1s; ++i) a.input_euler_angle_roll_pitch_euler_rate_yaw(0.0, 0.0, 0.5, kDt);
  const double before = a.target_yaw_rad();
  for (int i = 0; i < kSteps1s; ++i) a.input_euler_angle_roll_pitch_euler_rate_yaw(0.0, 0.0, 0.5, kDt);
  EXPECT_NEAR(a.target_yaw_rad() - before, 0.5, 1e-6);
}

TEST(AttitudeController, RateOutputsPushTowardsTheTargetWithinBounds) {
  AttitudeController a;
  const QuadState s = level_state();
  a.reset_to(s);
  for (int i = 0; i < 40; ++i) a.input_euler_angle_roll_pitch_yaw(0.3, -0.3, 0.5, false, kDt);
  const RateOutputs out = a.update(s, MotorLimits{}, kDt);
  EXPECT_GT(out.roll, 0.0);
  EXPECT_LT(out.pitch, 0.0);
  EXPECT_GT(out.yaw, 0.0);
  // a huge error saturates the normalised demands at +-1
  AttitudeController b;
  QuadState spinning = s;
  spinning.gyro_body_rad_s = Vec3(-100.0, 100.0, -100.0);
  const RateOutputs sat = b.update(spinning, MotorLimits{}, kDt);
  EXPECT_DOUBLE_EQ(sat.roll, 1.0);
  EXPECT_DOUBLE_EQ(sat.pitch, -1.0);
  EXPECT_DOUBLE_EQ(sat.yaw, 1.0);
}

TEST(AttitudeController, LevelAndOnTargetGivesNoDemand) {
  AttitudeController a;
  const QuadState s = level_state(0.7);
  a.reset_to(s);
  const RateOutputs out = a.update(s, MotorLimits{}, kDt);
  EXPECT_NEAR(out.roll, 0.0, 1e-12);
  EXPECT_NEAR(out.pitch, 0.0, 1e-12);
  EXPECT_NEAR(out.yaw, 0.0, 1e-12);
}

TEST(AttitudeController, MotorLimitsFreezeTheRateIntegrators) {
  // a steady rate error: the integrator grows the demand unless the mixer reports saturation
  QuadState s = level_state();
  s.gyro_body_rad_s = Vec3(-1.0, 0.0, -1.0);
  AttitudeController free_run, limited;
  free_run.reset_to(s);
  limited.reset_to(s);
  MotorLimits sat;
  sat.roll_pitch = true;
  sat.yaw = true;
  RateOutputs first_free{}, last_free{}, first_lim{}, last_lim{};
  for (int i = 0; i < kSteps1s; ++i) {
    last_free = free_run.update(s, MotorLimits{}, kDt);
    last_lim = limited.update(s, sat, kDt);
    if (i == 0) {
      first_free = last_free;
      first_lim = last_lim;
    }
  }
  EXPECT_GT(last_free.roll, first_free.roll + 0.05);
  EXPECT_GT(last_free.yaw, first_free.yaw);
  EXPECT_LT(last_lim.roll, last_free.roll);
  EXPECT_LT(last_lim.yaw, last_free.yaw);
  free_run.reset_rate_integrators();
  EXPECT_LT(free_run.update(s, MotorLimits{}, kDt).roll, last_free.roll);
}

TEST(AttitudeController, AngleBoostCompensatesTiltAndCutsWhenInverted) {
  QuadState s = level_state();
  EXPECT_NEAR(AttitudeController::boosted_throttle(0.4, s), 0.4, 1e-12);
  s.attitude = quaternion_from_euler(kPi / 4.0, 0.0, 0.0);
  EXPECT_NEAR(AttitudeController::boosted_throttle(0.4, s), 0.4 * std::sqrt(2.0), 1e-9);
  // boost is capped at 1/cos 60 deg = 2, then faded out by 2 cos(tilt)
  s.attitude = quaternion_from_euler(70.0 * kPi / 180.0, 0.0, 0.0);
  const double c = std::cos(70.0 * kPi / 180.0);
  EXPECT_NEAR(AttitudeController::boosted_throttle(0.4, s), 0.4 * 2.0 * c * 2.0, 1e-9);
  s.attitude = quaternion_from_euler(kPi, 0.0, 0.0);
  EXPECT_NEAR(AttitudeController::boosted_throttle(0.4, s), 0.0, 1e-12);
}

}  // namespace
}  // namespace skyweave::autopilot
