// Position controller (AC_PosControl shape): limit clamping, jerk/accel/speed-limited target shaping, lean
// direction and ANGLE_MAX bound, throttle around hover, integrator hand-over and freeze, stopping points.
#include "control/position_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "control/attitude_controller.hpp"
#include "control/motors.hpp"
#include "control/bits_test_support.hpp"
#include "dynamics/quad_dynamics.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;
constexpr double kDt = 0.0025;  // 400 Hz
constexpr int kSteps1s = 400;
constexpr double kHover = 0.39;

QuadState state_at(const Vec3& ned_m, double yaw_rad = 0.0) {
  QuadState s;
  s.position_ned_m = ned_m;
  s.attitude = quaternion_from_euler(0.0, 0.0, yaw_rad);
  return s;
}

PositionController controller_at(const QuadState& s) {
  PositionController p;
  p.set_max_speed_accel_xy(4.0, 2.0);
  p.set_max_speed_accel_z(1.5, 2.5, 1.0);
  p.init_xy(s, 0.0, 0.0);
  p.init_z(s, kHover, kHover);
  return p;
}

TEST(PositionController, LimitsAreClampedToUsableRanges) {
  PositionController p;
  p.set_max_speed_accel_xy(5.0, 100.0);
  EXPECT_DOUBLE_EQ(p.max_speed_xy(), 5.0);
  // never more horizontal acceleration than g tan(ANGLE_MAX) can give
  EXPECT_NEAR(p.max_accel_xy(), kG * std::tan(30.0 * kPi / 180.0), 1e-12);
  p.set_max_speed_accel_xy(0.0, 0.0);
  EXPECT_DOUBLE_EQ(p.max_speed_xy(), 0.1);
  EXPECT_DOUBLE_EQ(p.max_accel_xy(), 0.1);
  p.set_max_speed_accel_z(-3.0, -2.0, 0.0);
  EXPECT_DOUBLE_EQ(p.max_speed_down(), 3.0);
  EXPECT_DOUBLE_EQ(p.max_speed_up(), 2.0);
  EXPECT_DOUBLE_EQ(p.max_accel_z(), 0.1);
  p.set_max_speed_accel_z(0.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(p.max_speed_down(), 0.05);
  EXPECT_DOUBLE_EQ(p.max_speed_up(), 0.05);
}

TEST(PositionController, InitStartsFromTheCurrentState) {
  QuadState s = state_at(Vec3(3.0, -4.0, -6.0));
  s.velocity_ned_m_s = Vec3(1.0, 0.5, -0.25);
  const PositionController p = controller_at(s);
  EXPECT_TRUE(p.xy_active());
  EXPECT_DOUBLE_EQ(p.pos_target_xy().x(), 3.0);
  EXPECT_DOUBLE_EQ(p.pos_target_xy().y(), -4.0);
  EXPECT_DOUBLE_EQ(p.vel_desired_xy().x(), 1.0);
  EXPECT_DOUBLE_EQ(p.pos_target_z(), 6.0);
  EXPECT_DOUBLE_EQ(p.vel_desired_z(), 0.25);
}

TEST(PositionController, HorizontalMoveRespectsSpeedAndAccelWithoutOvershoot) {
  const QuadState s = state_at(Vec3::Zero());
  PositionController p = controller_at(s);
  const Vec2 goal(60.0, 0.0);
  Vec2 prev_vel = p.vel_desired_xy();
  double peak_speed = 0.0, peak_accel = 0.0, max_x = 0.0;
  for (int i = 0; i < 40 * kSteps1s; ++i) {
    p.input_pos_xy(goal, kDt);
    peak_speed = std::max(peak_speed, p.vel_desired_xy().norm());
    peak_accel = std::max(peak_accel, (p.vel_desired_xy() - prev_vel).norm() / kDt);
    max_x = std::max(max_x, p.pos_target_xy().x());
    prev_vel = p.vel_desired_xy();
    EXPECT_NEAR(p.pos_target_xy().y(), 0.0, 1e-12);
  }
  EXPECT_LE(peak_speed, 4.0 + 1e-6);
  EXPECT_GT(peak_speed, 3.9);  // it does cruise at the limit on a long leg
  EXPECT_LE(peak_accel, 2.0 + 1e-3);
  EXPECT_LE(max_x, goal.x() + 1e-3);
  EXPECT_NEAR(p.pos_target_xy().x(), goal.x(), 1e-3);
  EXPECT_NEAR(p.vel_desired_xy().norm(), 0.0, 1e-3);
}

TEST(PositionController, VelocityInputIsHeldToTheSpeedLimit) {
  const QuadState s = state_at(Vec3::Zero());
  PositionController p = controller_at(s);
  for (int i = 0; i < 10 * kSteps1s; ++i) p.input_vel_accel_xy(Vec2(0.0, 20.0), Vec2::Zero(), kDt);
  EXPECT_NEAR(p.vel_desired_xy().y(), 4.0, 1e-6);
  EXPECT_NEAR(p.vel_desired_xy().x(), 0.0, 1e-12);
  EXPECT_GT(p.pos_target_xy().y(), 20.0);  // the position target moves with it
}

TEST(PositionController, ClimbAndDescentRatesAreLimited) {
  const QuadState s = state_at(Vec3(0.0, 0.0, -10.0));
  PositionController p = controller_at(s);
  for (int i = 0; i < 5 * kSteps1s; ++i) p.input_vel_z(10.0, kDt);
  EXPECT_NEAR(p.vel_desired_z(), 2.5, 1e-6);
  // from +2.5 to -1.5 m/s at 1 m/s^2 with the jerk ramps: settled within 10 s
  for (int i = 0; i < 10 * kSteps1s; ++i) p.input_vel_z(-10.0, kDt);
  EXPECT_NEAR(p.vel_desired_z(), -1.5, 1e-6);
}

TEST(PositionController, AltitudeTargetIsReachedWithinTheVerticalLimits) {
  const QuadState s = state_at(Vec3(0.0, 0.0, -10.0));
  PositionController p = controller_at(s);
  double peak_up = 0.0, peak_down = 0.0, max_alt = 0.0;
  for (int i = 0; i < 20 * kSteps1s; ++i) {
    p.input_pos_vel_z(20.0, 0.0, kDt);
    peak_up = std::max(peak_up, p.vel_desired_z());
    max_alt = std::max(max_alt, p.pos_target_z());
  }
  EXPECT_NEAR(p.pos_target_z(), 20.0, 1e-3);
  // ArduPilot's shaping (AP_Math/control.cpp: half the stopping acceleration for the position stage, the jerk-limited
  // velocity stage after it) lets the kinematic target pass a 10 m step by about a centimetre before it settles
  EXPECT_LE(max_alt, 20.0 + 0.02);
  EXPECT_LE(peak_up, 2.5 + 1e-6);
  for (int i = 0; i < 20 * kSteps1s; ++i) {
    p.input_pos_vel_z(5.0, 0.0, kDt);
    peak_down = std::min(peak_down, p.vel_desired_z());
  }
  EXPECT_NEAR(p.pos_target_z(), 5.0, 1e-3);
  EXPECT_GE(peak_down, -1.5 - 1e-6);
}

// init_xy turns the current lean into the starting acceleration, so the first update_xy at the target asks for
// the same lean (fwd = -g tan(pitch), right = g tan(roll) / cos(pitch) and back); a level start (the ground
// hand-overs, which skip tan and cos) asks for exactly none, for any heading
TEST(PositionController, InitXyCarriesTheCurrentLeanIntoTheFirstStep) {
  for (const double yaw : {0.0, 0.7, -2.5}) {
    const QuadState s = state_at(Vec3(1.0, 2.0, -3.0), yaw);
    PositionController p;
    p.set_max_speed_accel_xy(4.0, 5.0);
    p.init_xy(s, 0.1, -0.15);
    Vec2 rp = p.update_xy(s, Heading::from_attitude(s.attitude), kDt);
    EXPECT_NEAR(rp.x(), 0.1, 1e-9) << "yaw " << yaw;
    EXPECT_NEAR(rp.y(), -0.15, 1e-9) << "yaw " << yaw;
    p.init_xy(s, 0.0, 0.2);  // pitch alone: no roll
    rp = p.update_xy(s, Heading::from_attitude(s.attitude), kDt);
    EXPECT_NEAR(rp.x(), 0.0, 1e-9) << "yaw " << yaw;
    EXPECT_NEAR(rp.y(), 0.2, 1e-9) << "yaw " << yaw;
    p.init_xy(s, 0.0, 0.0);
    rp = p.update_xy(s, Heading::from_attitude(s.attitude), kDt);
    EXPECT_EQ(rp.x(), 0.0) << "yaw " << yaw;
    EXPECT_EQ(rp.y(), 0.0) << "yaw " << yaw;
  }
}

TEST(PositionController, LeansTowardsTheTargetForTheHeading) {
  const QuadState at_target = state_at(Vec3::Zero());
  PositionController p = controller_at(at_target);
  // vehicle 5 m south of the target, facing north: nose down (negative pitch), no roll
  Vec2 rp = p.update_xy(state_at(Vec3(-5.0, 0.0, 0.0)), 0.0, kDt);
  EXPECT_LT(rp.y(), -0.01);
  EXPECT_NEAR(rp.x(), 0.0, 1e-9);
  // vehicle 5 m east of the target, facing north: roll left
  p = controller_at(at_target);
  rp = p.update_xy(state_at(Vec3(0.0, 5.0, 0.0)), 0.0, kDt);
  EXPECT_LT(rp.x(), -0.01);
  EXPECT_NEAR(rp.y(), 0.0, 1e-9);
  // vehicle south of the target, facing east: the target is on the left
  p = controller_at(at_target);
  rp = p.update_xy(state_at(Vec3(-5.0, 0.0, 0.0), kPi / 2.0), kPi / 2.0, kDt);
  EXPECT_LT(rp.x(), -0.01);
  EXPECT_NEAR(rp.y(), 0.0, 1e-9);
}

TEST(PositionController, LeanNeverExceedsAngleMax) {
  const QuadState at_target = state_at(Vec3::Zero());
  const double lim = 30.0 * kPi / 180.0;
  PositionController p = controller_at(at_target);
  const QuadState far = state_at(Vec3(-1000.0, -1000.0, 0.0));
  for (int i = 0; i < kSteps1s; ++i) {
    const Vec2 rp = p.update_xy(far, 0.0, kDt);
    // the NE acceleration is limited to g tan(ANGLE_MAX) as a vector
    const double tilt = std::atan(std::hypot(std::tan(rp.x()) / std::cos(rp.y()), std::tan(rp.y())));
    EXPECT_LE(tilt, lim + 1e-9);
    EXPECT_LT(rp.y(), 0.0);
    EXPECT_GT(rp.x(), 0.0);
  }
}

TEST(PositionController, ThrottleIsHoverAtRestAndMovesTowardsTheTarget) {
  const QuadState hover = state_at(Vec3(0.0, 0.0, -5.0));
  PositionController p = controller_at(hover);
  EXPECT_NEAR(p.update_z(hover, MotorLimits{}, kHover, kDt), kHover, 1e-12);
  p = controller_at(hover);
  EXPECT_GT(p.update_z(state_at(Vec3(0.0, 0.0, -3.0)), MotorLimits{}, kHover, kDt), kHover + 0.01);
  p = controller_at(hover);
  EXPECT_LT(p.update_z(state_at(Vec3(0.0, 0.0, -7.0)), MotorLimits{}, kHover, kDt), kHover - 0.01);
}

TEST(PositionController, InitZHandsTheThrottleToTheIntegrator) {
  const QuadState hover = state_at(Vec3(0.0, 0.0, -5.0));
  PositionController p;
  p.init_z(hover, 0.5, kHover);
  EXPECT_NEAR(p.update_z(hover, MotorLimits{}, kHover, kDt), 0.5, 1e-12);
}

TEST(PositionController, ThrottleLimitFreezesTheAccelIntegrator) {
  const QuadState hover = state_at(Vec3(0.0, 0.0, -5.0));
  const QuadState low = state_at(Vec3(0.0, 0.0, -3.0));
  PositionController free_run = controller_at(hover), limited = controller_at(hover);
  MotorLimits upper;
  upper.throttle_upper = true;
  double thr_free = 0.0, thr_limited = 0.0;
  for (int i = 0; i < kSteps1s; ++i) {
    thr_free = free_run.update_z(low, MotorLimits{}, kHover, kDt);
    thr_limited = limited.update_z(low, upper, kHover, kDt);
  }
  EXPECT_GT(thr_free, thr_limited + 0.01);
  EXPECT_GT(thr_limited, kHover);
}

TEST(PositionController, StoppingPointLiesAheadAlongTheVelocity) {
  PositionController p;
  p.set_max_speed_accel_xy(10.0, 2.5);
  QuadState s = state_at(Vec3(1.0, 2.0, -5.0));
  EXPECT_DOUBLE_EQ(p.stopping_point_xy(s).x(), 1.0);
  EXPECT_DOUBLE_EQ(p.stopping_point_xy(s).y(), 2.0);
  s.velocity_ned_m_s = Vec3(5.0, 0.0, -1.0);
  const Vec2 stop = p.stopping_point_xy(s);
  EXPECT_NEAR(stop.x(), 1.0 + inv_sqrt_controller(5.0, 1.0, 2.5), 1e-12);
  EXPECT_DOUBLE_EQ(stop.y(), 2.0);
  EXPECT_GT(stop.x(), 1.0 + 5.0 * 5.0 / (2.0 * 2.5) - 1e-9);  // at least the constant-deceleration distance
  // climbing at 1 m/s: the vertical stopping point is above
  EXPECT_GT(p.stopping_point_z(s), 5.0);
}

TEST(PositionController, ASettledHorizontalTargetIsPutExactlyAtRestAndMovesAgainOnANewTarget) {
  const QuadState s = state_at(Vec3::Zero());
  PositionController p = controller_at(s);
  const Vec2 goal(5.0, -3.0);
  int settled_at = -1;
  for (int i = 0; i < 60 * kSteps1s && settled_at < 0; ++i) {
    p.input_pos_xy(goal, kDt);
    if (p.pos_target_xy() == goal && p.vel_desired_xy() == Vec2::Zero()) settled_at = i;
  }
  ASSERT_GE(settled_at, 0);
  // not before the move is done: a 5.8 m move takes seconds
  EXPECT_GT(settled_at, 4 * kSteps1s);
  // at rest it stays exactly there
  for (int i = 0; i < kSteps1s; ++i) p.input_pos_xy(goal, kDt);
  EXPECT_EQ(p.pos_target_xy(), goal);
  EXPECT_EQ(p.vel_desired_xy(), Vec2::Zero());
  // a new destination, or the same one with a velocity, starts the shaping again
  // (the first step from rest changes the acceleration only; the velocity follows a step later)
  for (int i = 0; i < 10; ++i) p.input_pos_xy(Vec2(5.0, 0.0), kDt);
  EXPECT_GT(p.vel_desired_xy().y(), 0.0);
  PositionController q = controller_at(state_at(Vec3(goal.x(), goal.y(), 0.0)));
  for (int i = 0; i < 10; ++i) q.input_pos_xy(goal, kDt, Vec2(1.0, 0.0));
  EXPECT_GT(q.vel_desired_xy().x(), 0.0);
  // a velocity target from rest moves it too
  PositionController r = controller_at(s);
  for (int i = 0; i < 10; ++i) r.input_vel_accel_xy(Vec2(0.0, 2.0), Vec2::Zero(), kDt);
  EXPECT_GT(r.vel_desired_xy().y(), 0.0);
}

TEST(PositionController, AZeroVelocityTargetSettlesExactlyAtRest) {
  QuadState s = state_at(Vec3::Zero());
  s.velocity_ned_m_s = Vec3(0.3, -0.2, 0.0);
  PositionController p = controller_at(s);
  for (int i = 0; i < 30 * kSteps1s; ++i) p.input_vel_accel_xy(Vec2::Zero(), Vec2::Zero(), kDt);
  EXPECT_EQ(p.vel_desired_xy(), Vec2::Zero());
  const Vec2 held = p.pos_target_xy();
  for (int i = 0; i < kSteps1s; ++i) p.input_vel_accel_xy(Vec2::Zero(), Vec2::Zero(), kDt);
  EXPECT_EQ(p.pos_target_xy(), held);
}

TEST(PositionController, ASettledAltitudeTargetIsPutExactlyAtRestAndMovesAgainOnANewTarget) {
  const QuadState s = state_at(Vec3(0.0, 0.0, -10.0));
  PositionController p = controller_at(s);
  int settled_at = -1;
  for (int i = 0; i < 60 * kSteps1s && settled_at < 0; ++i) {
    p.input_pos_vel_z(12.0, 0.0, kDt);
    if (p.pos_target_z() == 12.0 && p.vel_desired_z() == 0.0) settled_at = i;
  }
  ASSERT_GE(settled_at, 0);
  EXPECT_GT(settled_at, 2 * kSteps1s);
  for (int i = 0; i < kSteps1s; ++i) p.input_pos_vel_z(12.0, 0.0, kDt);
  EXPECT_EQ(p.pos_target_z(), 12.0);
  EXPECT_EQ(p.vel_desired_z(), 0.0);
  for (int i = 0; i < 10; ++i) p.input_pos_vel_z(11.0, 0.0, kDt);
  EXPECT_LT(p.vel_desired_z(), 0.0);
  PositionController q = controller_at(state_at(Vec3(0.0, 0.0, -12.0)));
  for (int i = 0; i < 10; ++i) q.input_pos_vel_z(12.0, 0.5, kDt);
  EXPECT_GT(q.vel_desired_z(), 0.0);
}

// ulps between two finite doubles of the same sign
int64_t ulps_apart(double a, double b) {
  const int64_t ia = std::bit_cast<int64_t>(a), ib = std::bit_cast<int64_t>(b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(LeanAtan, SeriesIsWithinAnUlpOfLibmOverItsRange) {
  // dense sweep of the series range, and the small tangents of a hovering vehicle
  int64_t worst = 0;
  for (int i = -100000; i <= 100000; ++i) {
    const double t = kLeanAtanSeriesMax * i / 100000.0;
    worst = std::max(worst, ulps_apart(lean_atan(t), std::atan(t)));
  }
  for (double t = 1e-12; t < kLeanAtanSeriesMax; t *= 1.001) {
    worst = std::max(worst, ulps_apart(lean_atan(t), std::atan(t)));
    worst = std::max(worst, ulps_apart(lean_atan(-t), std::atan(-t)));
  }
  EXPECT_LE(worst, 1);
  // odd, and zero keeps its sign
  EXPECT_EQ(lean_atan(0.05), -lean_atan(-0.05));
  EXPECT_TRUE(std::signbit(lean_atan(-0.0)));
  EXPECT_EQ(lean_atan(0.0), 0.0);
}

TEST(LeanAtan, BeyondTheSeriesRangeItIsLibm) {
  for (const double t : {std::nextafter(kLeanAtanSeriesMax, 1.0), 0.2, -0.3, 0.577, -1.7, 40.0}) {
    EXPECT_EQ(lean_atan(t), std::atan(t)) << t;
  }
  EXPECT_TRUE(std::isnan(lean_atan(std::nan(""))));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(lean_atan(inf), std::atan(inf));
  EXPECT_EQ(lean_atan(-inf), std::atan(-inf));
}

// the paired series is the scalar one lane by lane, bit for bit, in and out of the series range
TEST(LeanAtan, PairIsTheScalarFormBitForBit) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> ts;
  for (int i = -2000; i <= 2000; ++i) ts.push_back(0.15 * i / 2000.0);
  for (double t = 1e-300; t < 1.0; t *= 1.37) {
    ts.push_back(t);
    ts.push_back(-t);
  }
  for (const double t : {0.0, -0.0, kLeanAtanSeriesMax, -kLeanAtanSeriesMax, std::nextafter(kLeanAtanSeriesMax, 1.0),
                         0.577, -40.0, inf, -inf, std::nan("")}) {
    ts.push_back(t);
  }
  const auto same = [](double x, double y) { return std::bit_cast<uint64_t>(x) == std::bit_cast<uint64_t>(y); };
  for (size_t i = 0; i < ts.size(); ++i) {
    for (const size_t j : {i, ts.size() - 1 - i, (i * 7919) % ts.size()}) {
      const std::array<double, 2> r = lean_atan_pair(ts[i], ts[j]);
      ASSERT_TRUE(same(r[0], lean_atan(ts[i]))) << ts[i] << " with " << ts[j];
      ASSERT_TRUE(same(r[1], lean_atan(ts[j]))) << ts[j] << " with " << ts[i];
    }
  }
}

// A whole flight of the inner loops (position and attitude control, mixer, physics) twice in lockstep: once with
// every function that has an AVX copy (cpu_copy.hpp) called as the vehicle calls it, once with the baseline copies
// (the *_plain forms). Any bit the copies give differently feeds back into the flight, so the states would part.
class CopiesFlight {
 public:
  explicit CopiesFlight(bool plain) : plain_(plain) {
    dynamics_.reset(Vec3(3.0, -2.0, 0.0), 2.8);
    motors_.set_armed(true);
    motors_.set_desired_spool(DesiredSpool::ThrottleUnlimited);
    position_.set_max_speed_accel_xy(10.0, 2.5);
    position_.set_max_speed_accel_z(1.5, 2.5, 1.0);
    position_.init_xy(state(), 0.0, 0.0);
    position_.init_z(state(), 0.0, kHover);
    attitude_.reset_to(state());
  }
  const QuadState& state() const { return dynamics_.state(); }
  const MotorCommands& commands() const { return cmd_; }
  void step(const Vec2& ne_m, double alt_m, double yaw_rad, const Vec3& wind_ned_m_s) {
    position_.input_pos_xy(ne_m, kDt);
    if (plain_) {
      position_.input_pos_vel_z_plain(alt_m, 0.0, kDt);
    } else {
      position_.input_pos_vel_z(alt_m, 0.0, kDt);
    }
    const Heading heading = Heading::from_attitude(state().attitude);
    const Vec2 lean =
        plain_ ? position_.update_xy_plain(state(), heading, kDt) : position_.update_xy(state(), heading, kDt);
    const double throttle = plain_ ? position_.update_z_plain(state(), motors_.limits(), kHover, kDt)
                                   : position_.update_z(state(), motors_.limits(), kHover, kDt);
    if (plain_) {
      attitude_.input_euler_angle_roll_pitch_yaw_plain(lean.x(), lean.y(), yaw_rad, true, kDt);
    } else {
      attitude_.input_euler_angle_roll_pitch_yaw(lean.x(), lean.y(), yaw_rad, true, kDt);
    }
    motors_.set_throttle(AttitudeController::boosted_throttle(throttle, state()));
    motors_.update_spool(kDt);
    const RateOutputs rpy = plain_ ? attitude_.update_plain(state(), motors_.limits(), kDt)
                                   : attitude_.update(state(), motors_.limits(), kDt);
    motors_.set_roll_pitch_yaw(rpy.roll, rpy.pitch, rpy.yaw);
    cmd_ = plain_ ? motors_.output_commands_plain() : motors_.output_commands();
    if (plain_) {
      dynamics_.step_plain(cmd_, kDt, wind_ned_m_s);
    } else {
      dynamics_.step(cmd_, kDt, wind_ned_m_s);
    }
  }

 private:
  bool plain_;
  QuadDynamics dynamics_;
  Motors motors_;
  AttitudeController attitude_;
  PositionController position_;
  MotorCommands cmd_;
};

using testing_bits::same_bits;

// input_pos_vel_z()'s, update_xy()'s and update_z()'s AVX copies (cpu_copy.hpp; on a CPU without AVX, or a build
// without the copies, both sides run the baseline) against the baseline copies, the *_plain forms: two controllers
// driven in lockstep with random states, headings, limits and targets (near and far, so both the linear and the
// square-root branches and the lean limit), odd dt, changed gains and ANGLE_MAX give the same bits at every step. A
// NaN only has to give a NaN (a copy may pick the other operand's NaN of a commutative operation).
TEST(ControllerCopies, PositionAvxCopiesGiveTheBaselineBitsForRandomInputs) {
  testing_bits::Lcg rng{0xD1B54A32D192ED03ULL};
  const auto uniform = [&](double lo, double hi) { return rng.uniform(lo, hi); };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto same = testing_bits::same_bits_or_both_nan;
  const double dts[] = {kDt, kDt, kDt, 0.05, 1.0 / 1200, 0.0, -kDt};  // the odd ones take the PIDs' slow path
  PositionController fast, plain;
  for (int i = 0; i < 60000; ++i) {
    QuadState s = state_at(Vec3(uniform(-50.0, 50.0), uniform(-50.0, 50.0), uniform(-30.0, 0.0)),
                           uniform(-3.2, 3.2));
    s.attitude = quaternion_from_euler(uniform(-0.6, 0.6), uniform(-0.6, 0.6), uniform(-3.2, 3.2));
    s.velocity_ned_m_s = Vec3(uniform(-12.0, 12.0), uniform(-12.0, 12.0), uniform(-3.0, 3.0));
    s.accel_ned_m_s2 = Vec3(uniform(-5.0, 5.0), uniform(-5.0, 5.0), uniform(-15.0, -5.0));
    if (i % 300 == 0) {  // a fresh pair, sometimes with other gains or ANGLE_MAX
      PositionParams params;
      if (i % 900 == 300) params.angle_max_rad = uniform(0.1, 1.2);
      if (i % 900 == 600) {
        params.vel_xy = PidGains{uniform(0.0, 3.0), uniform(0.0, 2.0), uniform(0.0, 1.0), uniform(0.0, 0.5),
                                 uniform(0.0, 10.0), uniform(0.0, 10.0), uniform(0.0, 10.0)};
        params.accel_z.ki = uniform(-0.1, 0.3);
      }
      fast = PositionController(params);
      fast.set_max_speed_accel_xy(uniform(1.0, 12.0), uniform(0.5, 5.0));
      fast.set_max_speed_accel_z(uniform(0.5, 3.0), uniform(0.5, 3.0), uniform(0.5, 3.0));
      fast.init_xy(s, uniform(-0.3, 0.3), uniform(-0.3, 0.3));
      fast.init_z(s, uniform(0.2, 0.6), kHover);
      plain = fast;
    }
    const double dt = dts[i % 7];
    // targets a metre or a hundred away: the position loops' square-root branch and the lean limit
    const double reach = i % 3 == 0 ? 100.0 : 1.0;
    const Vec2 target(uniform(-reach, reach), uniform(-reach, reach));
    const double alt = uniform(-reach, reach);
    fast.input_pos_xy(target, kDt);
    plain.input_pos_xy(target, kDt);
    // now and then the same altitude again (the held target's early return), a climb-rate feed-forward, odd dt
    const double vel_up = i % 5 == 0 ? uniform(-2.0, 2.0) : 0.0;
    const double alt_dt = i % 11 == 0 ? dt : kDt;
    fast.input_pos_vel_z(i % 9 == 0 ? fast.pos_target_z() : alt, vel_up, alt_dt);
    plain.input_pos_vel_z_plain(i % 9 == 0 ? plain.pos_target_z() : alt, vel_up, alt_dt);
    ASSERT_TRUE(same(fast.pos_target_z(), plain.pos_target_z()) && same(fast.vel_desired_z(), plain.vel_desired_z()))
        << "step " << i;
    Heading heading = Heading::from_attitude(s.attitude);
    if (i % 101 == 0) heading = Heading{-0.0, 1.0};
    if (i % 4001 == 0) s.velocity_ned_m_s.x() = nan;
    if (i % 4003 == 0) s.accel_ned_m_s2.z() = nan;
    MotorLimits limits;
    limits.throttle_lower = i % 13 == 0;
    limits.throttle_upper = i % 17 == 0;
    const Vec2 lean_fast = fast.update_xy(s, heading, dt), lean_plain = plain.update_xy_plain(s, heading, dt);
    const double thr_fast = fast.update_z(s, limits, kHover, dt);
    const double thr_plain = plain.update_z_plain(s, limits, kHover, dt);
    ASSERT_TRUE(same(lean_fast.x(), lean_plain.x()) && same(lean_fast.y(), lean_plain.y())) << "step " << i;
    ASSERT_TRUE(same(thr_fast, thr_plain) && same(fast.accel_target_z(), plain.accel_target_z())) << "step " << i;
  }
}

TEST(ControllerCopies, AFlightWithTheAvxCopiesHasTheBaselineFlightsBits) {
  CopiesFlight fast(false), plain(true);
  // take-off to 10 m, a 40 m leg with a turn across pi, a climb, a hover in gusts, the descent to the ground
  struct Leg {
    double until_s;
    Vec2 ne_m;
    double alt_m, yaw_rad;
  };
  const Leg legs[] = {{8.0, Vec2(3.0, -2.0), 10.0, 2.8},  {25.0, Vec2(40.0, 15.0), 10.0, -3.0},
                      {35.0, Vec2(40.0, 15.0), 18.0, 1.0}, {45.0, Vec2(38.0, 14.0), 18.0, 1.0},
                      {70.0, Vec2(38.0, 14.0), -1.0, 1.0}};
  double max_alt = 0.0;
  int leg = 0;
  for (int i = 0; i < 70 * kSteps1s; ++i) {
    const double t = i * kDt;
    while (t >= legs[leg].until_s) ++leg;
    const Vec3 wind = leg == 3 ? Vec3(4.0 * std::sin(t), 2.0, 0.5 * std::cos(3.0 * t)) : Vec3(1.0, 0.0, 0.0);
    fast.step(legs[leg].ne_m, legs[leg].alt_m, legs[leg].yaw_rad, wind);
    plain.step(legs[leg].ne_m, legs[leg].alt_m, legs[leg].yaw_rad, wind);
    const QuadState &a = fast.state(), &b = plain.state();
    ASSERT_TRUE(same_bits(fast.commands().pwm.data(), plain.commands().pwm.data(), 4) &&
                same_bits(a.position_ned_m.data(), b.position_ned_m.data(), 3) &&
                same_bits(a.velocity_ned_m_s.data(), b.velocity_ned_m_s.data(), 3) &&
                same_bits(a.attitude.coeffs().data(), b.attitude.coeffs().data(), 4) &&
                same_bits(a.gyro_body_rad_s.data(), b.gyro_body_rad_s.data(), 3))
        << "step " << i;
    max_alt = std::max(max_alt, -a.position_ned_m.z());
  }
  EXPECT_GT(max_alt, 17.0);                    // it flew the legs
  EXPECT_NEAR(fast.state().position_ned_m.x(), 38.0, 0.5);
  EXPECT_TRUE(fast.state().on_ground);         // and landed
}

}  // namespace
}  // namespace skyweave::autopilot
