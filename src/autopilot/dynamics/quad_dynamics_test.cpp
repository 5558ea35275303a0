#include "dynamics/quad_dynamics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

namespace skyweave::autopilot {
namespace {

// normalised PWM that gives thrust fraction t on every motor (inverse of the expo curve)
double pwm_for_thrust(const QuadParams& p, double t) {
  const double e = p.thrust_expo, b = 1.0 - e;
  const double c = (-b + std::sqrt(b * b + 4.0 * e * t)) / (2.0 * e);
  return p.pwm_thrust_min + (p.pwm_thrust_max - p.pwm_thrust_min) * c;
}

MotorCommands all(double pwm) {
  MotorCommands c;
  c.pwm.fill(pwm);
  return c;
}

TEST(QuadDynamics, HoverThrottleHoldsLevelHover) {
  QuadDynamics d;
  d.reset(Vec3(0, 0, -10), 0.3);
  const MotorCommands hover = all(pwm_for_thrust(d.params(), d.params().hover_thrust_fraction));
  d.mutable_state().motor_pwm = hover.pwm;  // already spinning at hover
  for (int i = 0; i < 1200 * 5; ++i) d.step(hover, 1.0 / 1200);
  const QuadState& s = d.state();
  EXPECT_NEAR(s.position_ned_m.z(), -10.0, 0.01);
  EXPECT_NEAR(s.velocity_ned_m_s.norm(), 0.0, 0.01);
  EXPECT_NEAR(d.roll_rad(), 0.0, 1e-9);
  EXPECT_NEAR(d.pitch_rad(), 0.0, 1e-9);
  EXPECT_NEAR(d.yaw_rad(), 0.3, 1e-9);  // yaw torques of the CW and CCW pairs cancel
  EXPECT_FALSE(s.on_ground);
}

TEST(QuadDynamics, FreeFallAcceleratesAtG) {
  QuadDynamics d;
  d.reset(Vec3(0, 0, -100), 0.0);
  for (int i = 0; i < 120; ++i) d.step(all(0.0), 1.0 / 1200);
  // 0.1 s of free fall: drag is still negligible
  EXPECT_NEAR(d.state().velocity_ned_m_s.z(), 0.980665, 0.002);
  EXPECT_NEAR(d.state().accel_ned_m_s2.z(), 9.80665, 0.05);
  EXPECT_NEAR(d.state().position_ned_m.z(), -100 + 0.5 * 9.80665 * 0.01, 0.002);
  // later body drag (CdA 0.174 m^2) slows the fall below g t
  for (int i = 0; i < 1080; ++i) d.step(all(0.0), 1.0 / 1200);
  EXPECT_LT(d.state().velocity_ned_m_s.z(), 9.80665);
  EXPECT_GT(d.state().velocity_ned_m_s.z(), 8.0);
}

TEST(QuadDynamics, GroundContactNoSinkingNoSliding) {
  QuadDynamics d;
  d.reset(Vec3(0, 0, -0.5), 0.0);
  d.mutable_state().velocity_ned_m_s = Vec3(3.0, 1.0, 0.0);
  for (int i = 0; i < 1200 * 2; ++i) d.step(all(0.0), 1.0 / 1200);
  const QuadState& s = d.state();
  EXPECT_TRUE(s.on_ground);
  EXPECT_DOUBLE_EQ(s.position_ned_m.z(), 0.0);
  EXPECT_DOUBLE_EQ(s.velocity_ned_m_s.norm(), 0.0);
  const double x = s.position_ned_m.x();
  for (int i = 0; i < 1200; ++i) d.step(all(0.1), 1.0 / 1200);  // idle spin: no lift
  EXPECT_DOUBLE_EQ(d.state().position_ned_m.x(), x);
  EXPECT_TRUE(d.state().on_ground);
}

TEST(QuadDynamics, ThrustAboveWeightLiftsOff) {
  QuadDynamics d;
  d.reset(Vec3::Zero(), 0.0);
  const MotorCommands climb = all(pwm_for_thrust(d.params(), 0.5));
  for (int i = 0; i < 1200; ++i) d.step(climb, 1.0 / 1200);
  EXPECT_FALSE(d.state().on_ground);
  // a = g (0.5/0.39 - 1) = 2.77 m/s^2 minus inflow loss; after 1 s about 1.3 m up
  EXPECT_LT(d.state().position_ned_m.z(), -1.0);
  EXPECT_GT(d.state().position_ned_m.z(), -1.5);
}

TEST(QuadDynamics, DifferentialThrustRollsRightAndYaws) {
  QuadDynamics d;
  d.reset(Vec3(0, 0, -20), 0.0);
  const double h = pwm_for_thrust(d.params(), 0.39);
  MotorCommands roll = all(h);
  roll.pwm[1] = pwm_for_thrust(d.params(), 0.45);  // left motor up -> roll right (positive)
  for (int i = 0; i < 120; ++i) d.step(roll, 1.0 / 1200);
  EXPECT_GT(d.state().gyro_body_rad_s.x(), 0.1);
  d.reset(Vec3(0, 0, -20), 0.0);
  MotorCommands yaw = all(h);
  yaw.pwm[0] = yaw.pwm[1] = pwm_for_thrust(d.params(), 0.42);  // CCW pair up -> yaw clockwise (positive)
  for (int i = 0; i < 120; ++i) d.step(yaw, 1.0 / 1200);
  EXPECT_GT(d.state().gyro_body_rad_s.z(), 0.01);
  EXPECT_NEAR(d.state().gyro_body_rad_s.x(), 0.0, 1e-9);
}

TEST(QuadDynamics, SameInputsSameState) {
  QuadDynamics a, b;
  a.reset(Vec3(0, 0, -5), 0.1);
  b.reset(Vec3(0, 0, -5), 0.1);
  MotorCommands c;
  c.pwm = {0.5, 0.45, 0.48, 0.52};
  for (int i = 0; i < 5000; ++i) {
    a.step(c, 1.0 / 1200);
    b.step(c, 1.0 / 1200);
  }
  EXPECT_EQ(a.state().position_ned_m, b.state().position_ned_m);
  EXPECT_EQ(a.state().attitude.coeffs(), b.state().attitude.coeffs());
}

}  // namespace
}  // namespace skyweave::autopilot

namespace skyweave::autopilot {
namespace {

TEST(QuadDynamics, ReferenceSpeedIsSteadyAtReferenceLean) {
  // SITL's frame reference: 15.08 m/s at 45 degrees of lean in level flight
  QuadDynamics d;
  d.reset(Vec3(0, 0, -50), 0.0);
  QuadState& s = d.mutable_state();
  s.attitude = quaternion_from_euler(0.0, -45.0 * 3.14159265358979323846 / 180.0, 0.0);
  s.velocity_ned_m_s = Vec3(15.08, 0.0, 0.0);
  s.on_ground = false;
  // thrust for level flight plus what the inflow through the tilted discs costs
  const double a = 45.0 * 3.14159265358979323846 / 180.0;
  const double per_motor_n = 3.0 * 9.80665 / std::cos(a) / 4.0 + d.inflow_loss_n(15.08 * std::sin(a));
  const MotorCommands c = all(pwm_for_thrust(d.params(), per_motor_n / d.max_thrust_per_motor_n()));
  s.motor_pwm = c.pwm;
  d.step(c, 1.0 / 1200);
  EXPECT_NEAR(d.state().accel_ned_m_s2.x(), 0.0, 0.05);
  // (the momentum drag also lifts a little along the tilted body x axis; the altitude controller trims that)
  EXPECT_LT(d.state().accel_ned_m_s2.z(), 0.0);
}

}  // namespace
}  // namespace skyweave::autopilot

namespace skyweave::autopilot {
namespace {

TEST(QuadDynamics, YawFromQuaternionHasTheBitsOfTheEulerYaw) {
  // the ground contact's levelling uses the yaw alone; it must be the same number as the full Euler conversion's
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.01;
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(std::cos(t), 0.3 * std::sin(3.1 * t), -0.2 * std::cos(1.7 * t), std::sin(0.9 * t)).normalized();
    EXPECT_EQ(std::bit_cast<uint64_t>(yaw_from_quaternion(q)), std::bit_cast<uint64_t>(euler_from_quaternion(q).z()))
        << i;
  }
}

}  // namespace
}  // namespace skyweave::autopilot

namespace skyweave::autopilot {
namespace {

// step() skips the arithmetic when a resting vehicle's state and inputs repeat a step that changed nothing: its result
// must be what the full step computes (a fresh model, whose first step always computes, is the reference)
QuadState full_step(const QuadState& from, const MotorCommands& cmd, double dt_s, const Vec3& wind) {
  QuadDynamics fresh;
  fresh.mutable_state() = from;
  fresh.step(cmd, dt_s, wind);
  EXPECT_FALSE(fresh.last_step_was_rest());
  return fresh.state();
}

// nan_for_nan: NaN for NaN, and every other value bit for bit. Where two NaNs meet in an addition or a multiplication,
// x86 returns the first operand's, and the compiler orders the operands of these commutative operations as its
// register allocation suits each copy, so a NaN's sign may differ between the step's two copies
void expect_same_bits(const QuadState& a, const QuadState& b, bool nan_for_nan = false) {
  const auto same = [nan_for_nan](const double* x, const double* y, int n) {
    for (int i = 0; i < n; ++i) {
      if (nan_for_nan && (std::isnan(x[i]) || std::isnan(y[i]))) {
        if (std::isnan(x[i]) != std::isnan(y[i])) return false;
      } else if (std::memcmp(x + i, y + i, sizeof(double)) != 0) {
        return false;
      }
    }
    return true;
  };
  EXPECT_EQ(a.on_ground, b.on_ground);
  EXPECT_TRUE(same(a.position_ned_m.data(), b.position_ned_m.data(), 3));
  EXPECT_TRUE(same(a.velocity_ned_m_s.data(), b.velocity_ned_m_s.data(), 3));
  EXPECT_TRUE(same(a.accel_ned_m_s2.data(), b.accel_ned_m_s2.data(), 3));
  EXPECT_TRUE(same(a.attitude.coeffs().data(), b.attitude.coeffs().data(), 4));
  EXPECT_TRUE(same(a.gyro_body_rad_s.data(), b.gyro_body_rad_s.data(), 3));
  EXPECT_TRUE(same(a.motor_pwm.data(), b.motor_pwm.data(), 4));
  EXPECT_TRUE(same(a.motor_thrust_n.data(), b.motor_thrust_n.data(), 4));
}

// one step of `d` against the full step from the same state; returns whether `d` skipped it
bool step_matches_full_step(QuadDynamics& d, const MotorCommands& cmd, double dt_s, const Vec3& wind = Vec3::Zero()) {
  const QuadState expected = full_step(d.state(), cmd, dt_s, wind);
  d.step(cmd, dt_s, wind);
  expect_same_bits(d.state(), expected);
  return d.last_step_was_rest();
}

TEST(QuadDynamics, RestingOnTheGroundSkipsStepsWithTheFullStepsResult) {
  QuadDynamics d;
  d.reset(Vec3(2.0, -1.0, 0.0), 0.7);
  const double dt = 1.0 / 400;
  int skipped = 0;
  for (int i = 0; i < 50; ++i) skipped += step_matches_full_step(d, all(0.0), dt);
  EXPECT_GE(skipped, 45);  // the motors-off rest is a fixed point after a step or two
  // a steady idle spin below the thrust threshold rests as well, once the slew has reached it
  skipped = 0;
  for (int i = 0; i < 50; ++i) skipped += step_matches_full_step(d, all(0.1), dt);
  EXPECT_GE(skipped, 40);
}

TEST(QuadDynamics, AChangedInputOrStateEndsTheRest) {
  QuadDynamics d;
  d.reset(Vec3::Zero(), 0.2);
  const double dt = 1.0 / 400;
  for (int i = 0; i < 10; ++i) d.step(all(0.0), dt);
  ASSERT_TRUE(d.last_step_was_rest());
  EXPECT_FALSE(step_matches_full_step(d, all(0.05), dt));  // a motor command
  for (int i = 0; i < 10; ++i) d.step(all(0.05), dt);
  ASSERT_TRUE(d.last_step_was_rest());
  EXPECT_FALSE(step_matches_full_step(d, all(0.05), dt, Vec3(3.0, 0.0, 0.0)));  // wind
  for (int i = 0; i < 10; ++i) d.step(all(0.05), dt);
  ASSERT_TRUE(d.last_step_was_rest());
  EXPECT_FALSE(step_matches_full_step(d, all(0.05), dt / 2));  // the step length
  for (int i = 0; i < 10; ++i) d.step(all(0.05), dt);
  ASSERT_TRUE(d.last_step_was_rest());
  d.mutable_state().attitude = quaternion_from_euler(0.01, 0.0, 1.0);  // someone moved the state
  EXPECT_FALSE(step_matches_full_step(d, all(0.05), dt));
  for (int i = 0; i < 10; ++i) d.step(all(0.05), dt);
  ASSERT_TRUE(d.last_step_was_rest());
  EXPECT_FALSE(step_matches_full_step(d, all(0.7), dt));  // full throttle: lifts off, never a rest in the air
  for (int i = 0; i < 400; ++i) EXPECT_FALSE(step_matches_full_step(d, all(0.7), dt));
  EXPECT_FALSE(d.state().on_ground);
}

}  // namespace
}  // namespace skyweave::autopilot

namespace skyweave::autopilot {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// run_motors' slew limit and thrust curve written motor by motor (the two-wide vector code must match it bit for bit,
// NaN and -0 included): demand clamped to [0, 1], slewed by at most slew dt, thrust c (lin + quad c) less the inflow
// loss, never negative, none from a motor below its thrust threshold
void reference_motor(const QuadDynamics& d, double was, double cmd, double dt, double climb_in_m_s, double& pwm,
                     double& thrust) {
  const QuadParams& p = d.params();
  const auto clamp = [](double v, double lo, double hi) { return std::min(std::max(v, lo), hi); };
  const double change = p.motor_slew_per_s * dt, loss = d.inflow_loss_n(climb_in_m_s);
  const double lin = d.max_thrust_per_motor_n() * (1.0 - p.thrust_expo);
  const double quad = d.max_thrust_per_motor_n() * p.thrust_expo;
  pwm = clamp(clamp(cmd, 0.0, 1.0), was - change, was + change);
  const double c = clamp((pwm - p.pwm_thrust_min) * (1.0 / (p.pwm_thrust_max - p.pwm_thrust_min)), 0.0, 1.0);
  thrust = c > 0.0 ? std::max(c * (lin + quad * c) - loss, 0.0) : 0.0;
}

TEST(QuadDynamics, MotorsMatchTheMotorByMotorSlewAndThrustBitForBit) {
  const double nan = std::nan("");
  const std::array<double, 12> commands{-0.5, -0.0, 0.0, 0.1, 0.15, 0.1500001, 0.4, 0.95, 0.97, 1.0, 1.5, nan};
  const std::array<double, 7> before{0.0, -0.0, 0.15, 0.3, 0.6, 0.999, nan};
  int compared = 0;
  for (const double dt : {1.0 / 400, 0.1}) {
    for (const double vz : {-4.0, 0.0, 6.0}) {  // NED: climbing (inflow loss), hovering, descending (inflow gain)
      for (const double was : before) {
        QuadDynamics d;
        d.reset(Vec3(0, 0, -50), 0.0);  // level: the body z velocity is the NED one, bit for bit
        d.mutable_state().velocity_ned_m_s = Vec3(0.0, 0.0, vz);
        d.mutable_state().motor_pwm = {was, was, was, was};
        // four different commands per step, one per motor, cycling through the list
        for (size_t k = 0; k < commands.size(); ++k) {
          QuadDynamics m = d;
          MotorCommands cmd;
          for (size_t i = 0; i < 4; ++i) cmd.pwm[i] = commands[(k + 5 * i) % commands.size()];
          m.step(cmd, dt);
          for (size_t i = 0; i < 4; ++i) {
            double pwm = 0.0, thrust = 0.0;
            reference_motor(d, was, cmd.pwm[i], dt, -vz, pwm, thrust);
            EXPECT_TRUE(same_bits(m.state().motor_pwm[i], pwm))
                << "motor " << i << " was " << was << " cmd " << cmd.pwm[i];
            EXPECT_TRUE(same_bits(m.state().motor_thrust_n[i], thrust))
                << "motor " << i << " was " << was << " cmd " << cmd.pwm[i] << " vz " << vz << ": "
                << m.state().motor_thrust_n[i] << " vs " << thrust;
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 3 * 7 * 12 * 4);
}

TEST(QuadDynamics, RotationRateIsClampedAt2000DegPerS) {
  QuadDynamics d;
  d.reset(Vec3(0, 0, -50), 0.0);
  const double limit = 2000.0 * 3.14159265358979323846 / 180.0;
  d.mutable_state().gyro_body_rad_s = Vec3(100.0, -100.0, 100.0);
  d.step(all(0.0), 1.0 / 400);
  EXPECT_EQ(d.state().gyro_body_rad_s, Vec3(limit, -limit, limit));
  d.mutable_state().gyro_body_rad_s = Vec3(-100.0, 100.0, -100.0);
  d.step(all(0.0), 1.0 / 400);
  EXPECT_EQ(d.state().gyro_body_rad_s, Vec3(-limit, limit, -limit));
}


TEST(QuadDynamics, FirstOrderRenormalisationKeepsTheAttitudeAUnitQuaternion) {
  QuadDynamics d;
  d.reset(Vec3(0, 0, -1000), 0.4);
  double worst = 0.0;
  for (int i = 0; i < 400 * 20; ++i) {
    // tumbling at up to ~10 rad/s about every axis (far beyond a flight's rates): q grows by |w dt / 2|^2 a step
    d.mutable_state().gyro_body_rad_s = Vec3(6.0 * std::sin(i * 1e-3), -5.0, 7.0 * std::cos(i * 7e-4));
    d.step(all(0.5), 1.0 / 400);
    worst = std::max(worst, std::fabs(d.state().attitude.squaredNorm() - 1.0));
  }
  EXPECT_LT(worst, 5e-8);  // one step leaves (3/4) |w dt / 2|^4: 2e-8 at 10 rad/s, 1e-10 at a flight's 3 rad/s
  EXPECT_GT(worst, 0.0);  // the correction is first order: not exactly 1, which a test of the sqrt would see
}

}  // namespace
}  // namespace skyweave::autopilot

namespace skyweave::autopilot {
namespace {

// step() (SSE2 lane pairs on x86-64) against step_plain() (Eigen alone) from the same state: every field bit for bit
void expect_step_matches_plain(const QuadDynamics& from, const MotorCommands& cmd, double dt_s, const Vec3& wind) {
  QuadDynamics fast = from, plain = from;
  fast.step(cmd, dt_s, wind);
  plain.step_plain(cmd, dt_s, wind);
  expect_same_bits(fast.state(), plain.state());
}

TEST(QuadDynamics, StepHasThePlainStepsBitsInRandomStates) {
  std::mt19937_64 rng(12);  // fixed seed: the same cases every run
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto vec = [&](double scale) { return Vec3(scale * unit(rng), scale * unit(rng), scale * unit(rng)); };
  for (int i = 0; i < 20000; ++i) {
    QuadDynamics d;
    d.reset(Vec3::Zero(), 0.0);
    QuadState& s = d.mutable_state();
    const double tumble = i % 4 == 0 ? 3.0 : 0.3;  // a quarter far from level, the rest near it
    s.attitude = quaternion_from_euler(tumble * unit(rng), tumble * unit(rng), 3.2 * unit(rng));
    if (i % 7 == 0) s.attitude.coeffs() *= 1.0 + 1e-9 * unit(rng);  // as the first-order renormalisation leaves it
    s.position_ned_m = vec(50.0);
    s.position_ned_m.z() = i % 5 == 0 ? 1e-3 * unit(rng) : -std::fabs(s.position_ned_m.z());  // some on the ground
    s.on_ground = i % 10 == 0;
    s.velocity_ned_m_s = vec(i % 3 == 0 ? 25.0 : 3.0);
    s.gyro_body_rad_s = vec(i % 11 == 0 ? 60.0 : 4.0);  // some beyond the 2000 deg/s clamp
    s.accel_ned_m_s2 = vec(5.0);
    for (double& p : s.motor_pwm) p = 0.5 + 0.5 * unit(rng);
    MotorCommands cmd;
    for (double& p : cmd.pwm) p = 0.5 + 0.6 * unit(rng);
    const double dt = i % 9 == 0 ? 0.05 : 1.0 / 400;
    expect_step_matches_plain(d, cmd, dt, i % 2 == 0 ? Vec3::Zero() : vec(8.0));
    if (HasFailure()) FAIL() << "case " << i;
  }
}

TEST(QuadDynamics, StepHasThePlainStepsBitsAlongAFlight) {
  // take-off, a climbing, yawing, rolling flight and the landing, one step against the other at every step
  QuadDynamics fast, plain;
  fast.reset(Vec3(1.0, 2.0, 0.0), 0.4);
  plain.reset(Vec3(1.0, 2.0, 0.0), 0.4);
  for (int i = 0; i < 400 * 30; ++i) {
    MotorCommands cmd;
    const double t = i / 400.0;
    const double base = t < 10.0 ? 0.55 : 0.35;
    cmd.pwm = {base + 0.03 * std::sin(t), base - 0.03 * std::sin(t), base + 0.02 * std::cos(2 * t), base};
    const Vec3 wind(2.0 * std::sin(0.1 * t), 1.0, 0.0);
    fast.step(cmd, 1.0 / 400, wind);
    plain.step_plain(cmd, 1.0 / 400, wind);
    expect_same_bits(fast.state(), plain.state());
    if (HasFailure()) FAIL() << "step " << i;
  }
  EXPECT_TRUE(fast.state().on_ground);  // it flew and came back down
}

TEST(QuadDynamics, StepHasThePlainStepsBitsForNaNAndSignedZero) {
  const double nan = std::nan("");
  for (int k = 0; k < 6; ++k) {
    QuadDynamics d;
    d.reset(Vec3(0, 0, -10), 0.2);
    QuadState& s = d.mutable_state();
    s.on_ground = false;
    s.motor_pwm = {0.5, 0.5, 0.5, 0.5};
    MotorCommands cmd = all(0.5);
    Vec3 wind = Vec3::Zero();
    if (k == 0) s.velocity_ned_m_s = Vec3(-0.0, 0.0, -0.0);
    if (k == 1) s.gyro_body_rad_s = Vec3(nan, 0.0, 0.1);
    if (k == 2) s.velocity_ned_m_s = Vec3(0.0, nan, 0.0);
    if (k == 3) cmd.pwm[2] = nan;
    if (k == 4) wind = Vec3(0.0, 0.0, -nan);
    if (k == 5) s.attitude.coeffs()[1] = nan;
    QuadDynamics fast = d, plain = d;
    fast.step(cmd, 1.0 / 400, wind);
    plain.step_plain(cmd, 1.0 / 400, wind);
    expect_same_bits(fast.state(), plain.state(), /*nan_for_nan=*/true);
    if (HasFailure()) FAIL() << "case " << k;
  }
}

}  // namespace
}  // namespace skyweave::autopilot
