// Closed-loop step responses of the cascaded controllers on the SITL "+" quad model.
#include "control/control_stack.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skyweave::autopilot {
namespace {

constexpr double kDt = 0.0025;  // 400 Hz

struct Flight {
  ControlStack stack;
  explicit Flight(double alt_m, int physics_substeps = 1) {
    stack.physics_substeps = physics_substeps;
    stack.dynamics.reset(Vec3(0, 0, -alt_m), 0.0);
    stack.motors.set_armed(true);
    stack.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
    for (int i = 0; i < 400; ++i) stack.motors.output(kDt);  // fully spooled
    stack.position.init_xy(stack.state(), 0, 0);
    stack.position.init_z(stack.state(), 0.39, 0.39);
    stack.attitude.reset_to(stack.state());
    stack.position.set_max_speed_accel_xy(10.0, 2.5);
    stack.position.set_max_speed_accel_z(1.5, 2.5, 1.0);
  }
  void step_to(const Vec2& ne, double alt) {
    stack.position.input_pos_xy(ne, kDt);
    stack.position.input_pos_vel_z(alt, 0.0, kDt);
    const Vec2 rp = stack.position.update_xy(stack.state(), 0.0, kDt);
    stack.throttle = stack.position.update_z(stack.state(), stack.motors.limits(), 0.39, kDt);
    stack.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), 0.0, true, kDt);
    stack.run(kDt);
  }
  double alt() const { return -stack.state().position_ned_m.z(); }
  double east() const { return stack.state().position_ned_m.y(); }
};

TEST(ControlStack, HoverHoldsPosition) {
  Flight f(5.0);
  for (int i = 0; i < 400 * 10; ++i) f.step_to(Vec2::Zero(), 5.0);
  EXPECT_NEAR(f.alt(), 5.0, 0.01);
  EXPECT_NEAR(f.stack.state().position_ned_m.head<2>().norm(), 0.0, 0.01);
}

TEST(ControlStack, AltitudeStepFiveMetres) {
  Flight f(2.0);
  double peak = 0, settled_at = -1, peak_climb = 0;
  for (int i = 0; i < 400 * 15; ++i) {
    f.step_to(Vec2::Zero(), 7.0);
    const double t = (i + 1) * kDt;
    peak = std::max(peak, f.alt());
    peak_climb = std::max(peak_climb, -f.stack.state().velocity_ned_m_s.z());
    if (std::fabs(f.alt() - 7.0) > 0.1) settled_at = -1;
    else if (settled_at < 0) settled_at = t;
  }
  EXPECT_LT(peak - 7.0, 0.2);      // overshoot
  EXPECT_GT(settled_at, 2.0);      // it takes time: 1 m/s^2, 2.5 m/s limits
  EXPECT_LT(settled_at, 7.0);      // within 0.1 m
  EXPECT_LE(peak_climb, 2.5 + 0.05);
  EXPECT_NEAR(f.alt(), 7.0, 0.02);
}

TEST(ControlStack, HorizontalStepFiveMetres) {
  Flight f(5.0);
  double peak = 0, within = -1;
  for (int i = 0; i < 400 * 10; ++i) {
    f.step_to(Vec2(0.0, 5.0), 5.0);
    const double t = (i + 1) * kDt;
    peak = std::max(peak, f.east());
    if (within < 0 && std::fabs(f.east() - 5.0) < 0.5) within = t;
    EXPECT_LT(std::fabs(f.stack.dynamics.roll_rad()), 0.5236 + 0.02);  // ANGLE_MAX
  }
  EXPECT_LT(peak - 5.0, 0.3);
  EXPECT_GT(within, 1.5);
  EXPECT_LT(within, 4.0);
  EXPECT_NEAR(f.east(), 5.0, 0.05);
  EXPECT_NEAR(f.alt(), 5.0, 0.05);
}

// The vehicle steps its physics once per 400 Hz control period (Vehicle: physics at >= 400 Hz); SITL steps it at
// 1200 Hz. The same climbing, flying step flown both ways stays within millimetres and thousandths of a radian.
TEST(ControlStack, PhysicsAt400HzFliesLike1200Hz) {
  Flight one(2.0, 1), three(2.0, 3);
  double worst_pos_m = 0, worst_vel_m_s = 0, worst_roll_rad = 0;
  for (int i = 0; i < 400 * 12; ++i) {
    one.step_to(Vec2(0.0, 5.0), 7.0);
    three.step_to(Vec2(0.0, 5.0), 7.0);
    worst_pos_m = std::max(worst_pos_m, (one.stack.state().position_ned_m - three.stack.state().position_ned_m).norm());
    worst_vel_m_s =
        std::max(worst_vel_m_s, (one.stack.state().velocity_ned_m_s - three.stack.state().velocity_ned_m_s).norm());
    worst_roll_rad = std::max(worst_roll_rad, std::fabs(one.stack.dynamics.roll_rad() - three.stack.dynamics.roll_rad()));
  }
  EXPECT_LT(worst_pos_m, 0.01);
  EXPECT_LT(worst_vel_m_s, 0.02);
  EXPECT_LT(worst_roll_rad, 0.005);
  EXPECT_NEAR(one.east(), 5.0, 0.05);
  EXPECT_NEAR(one.alt(), 7.0, 0.05);
}

TEST(ControlStack, RateLoopsRestOnlyWhileTheMotorsIgnoreThemAndThePidsAreReset) {
  ControlStack stack;
  stack.dynamics.reset(Vec3::Zero(), 0.0);
  stack.attitude.reset_to(stack.state());
  // disarmed and reset: the rate loops are left out, so the PIDs still wait for their reset
  stack.attitude.reset_rate_integrators();
  for (int i = 0; i < 3; ++i) {
    stack.run(kDt);
    EXPECT_TRUE(stack.attitude.rate_reset_pending());
  }
  // ground idle, then spooling motors, which use the demands: they run although reset
  stack.motors.set_armed(true);
  stack.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  for (int i = 0; i < 400 && stack.motors.demands_ignored(); ++i) {
    stack.attitude.reset_rate_integrators();
    stack.run(kDt);
    EXPECT_EQ(stack.attitude.rate_reset_pending(), stack.motors.demands_ignored()) << i;
  }
  EXPECT_EQ(stack.motors.spool_state(), SpoolState::SpoolingUp);
  EXPECT_FALSE(stack.attitude.rate_reset_pending());
}

}  // namespace
}  // namespace skyweave::autopilot
