// Motor output stage: spool state machine and its MOT_SPOOL_TIME timing, "+" mixing, saturation flags, disarmed
// output (ArduPilot AP_MotorsMulticopter / AP_MotorsMatrix behaviour).
#include "control/motors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "control/bits_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using testing_bits::Lcg;
using testing_bits::same_bits;
using testing_bits::same_bits_or_both_nan;

// The mixer as a plain scalar loop over the AP_MotorsMatrix "+" factor table (the matrix form, one motor at a time)
// and the expo inverse per motor: the identity test compares Motors' written-out, two-lane mixer against it.
struct ReferenceMix {
  std::array<double, 4> pwm{};
  MotorLimits limits;
  double throttle_out = 0.0;
};
ReferenceMix reference_mix(const MotorsParams& p, double roll, double pitch, double yaw, double throttle_in,
                           double thrust_max) {
  constexpr std::array<double, 4> kRoll{-0.5, 0.5, 0.0, 0.0}, kPitch{0.0, 0.0, 0.5, -0.5}, kYaw{0.5, 0.5, -0.5, -0.5};
  const auto clamp = [](double v, double lo, double hi) { return std::min(std::max(v, lo), hi); };
  ReferenceMix r;
  double throttle = throttle_in;
  if (throttle <= 0.0) {
    throttle = 0.0;
    r.limits.throttle_lower = true;
  }
  if (throttle >= thrust_max) {
    throttle = thrust_max;
    r.limits.throttle_upper = true;
  }
  std::array<double, 4> rp{};
  double rp_low = 0.0, rp_high = 0.0;
  for (int i = 0; i < 4; ++i) {
    rp[i] = roll * kRoll[i] + pitch * kPitch[i];
    rp_low = std::min(rp_low, rp[i]);
    rp_high = std::max(rp_high, rp[i]);
  }
  if (rp_high - rp_low > 1.0) {
    const double s = 1.0 / (rp_high - rp_low);
    for (double& v : rp) v *= s;
    r.limits.roll_pitch = true;
  }
  if (std::fabs(yaw) > 0.2) {
    const double thr_best = std::min(0.5, throttle);
    double allowed = 1.0;
    for (int i = 0; i < 4; ++i) {
      const double room = (yaw * kYaw[i] > 0.0) ? 1.0 - (thr_best + rp[i]) : thr_best + rp[i];
      allowed = std::min(allowed, std::max(room, 0.0) / 0.5);
    }
    allowed = std::max(allowed, 0.2);
    if (std::fabs(yaw) > allowed) {
      r.limits.yaw = true;
      yaw = std::copysign(allowed, yaw);
    }
  }
  std::array<double, 4> out{};
  double low = 1.0, high = -1.0;
  for (int i = 0; i < 4; ++i) {
    out[i] = rp[i] + yaw * kYaw[i];
    low = std::min(low, out[i]);
    high = std::max(high, out[i]);
  }
  if (high - low > 1.0) {
    const double s = 1.0 / (high - low);
    for (double& v : out) v *= s;
    low *= s;
    high *= s;
    r.limits.roll_pitch = true;
    r.limits.yaw = true;
  }
  double thr = throttle;
  if (thr + low < 0.0) thr = -low;
  if (thr + high > 1.0) {
    thr = 1.0 - high;
    r.limits.throttle_upper = true;
  }
  const double e = p.thrust_expo, b = 1.0 - e;
  for (int i = 0; i < 4; ++i) {
    const double t = clamp(out[i] + thr, 0.0, 1.0);
    const double c = e <= 0.0 ? t : (-b + std::sqrt(b * b + 4.0 * e * t)) / (2.0 * e);
    r.pwm[i] = p.spin_min + (p.spin_max - p.spin_min) * c;
  }
  r.throttle_out = thr;
  return r;
}

// 0.0625 s steps with MOT_SPOOL_TIME 0.5 s: every ramp takes exactly 8 steps (binary-exact fractions)
constexpr double kDt = 0.0625;
constexpr int kRampSteps = 8;
constexpr int kRight = 0, kLeft = 1, kFront = 2, kBack = 3;

bool all_limits(const MotorLimits& l) { return l.roll_pitch && l.yaw && l.throttle_lower && l.throttle_upper; }

/// Armed motors run to ThrottleUnlimited.
Motors spooled_motors() {
  Motors m;
  m.set_armed(true);
  m.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  for (int i = 0; i < 3 * kRampSteps; ++i) m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::ThrottleUnlimited);
  return m;
}

TEST(Motors, DisarmedOutputIsZeroWithEveryLimitSet) {
  Motors m;
  m.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  m.set_throttle(0.8);
  for (int i = 0; i < 20; ++i) {
    const MotorCommands c = m.output(kDt);
    for (double pwm : c.pwm) EXPECT_EQ(pwm, 0.0);
  }
  EXPECT_EQ(m.spool_state(), SpoolState::ShutDown);
  EXPECT_EQ(m.throttle_out(), 0.0);
  EXPECT_TRUE(all_limits(m.limits()));
}

TEST(Motors, GroundIdleRampsToSpinArmInSpoolTime) {
  Motors m;
  m.set_armed(true);
  m.set_desired_spool(DesiredSpool::GroundIdle);
  // first output leaves ShutDown with the motors still stopped
  EXPECT_EQ(m.output(kDt).pwm[0], 0.0);
  EXPECT_EQ(m.spool_state(), SpoolState::GroundIdle);
  // AP_MotorsMulticopter GROUND_IDLE: the spin-up ratio (of MOT_SPIN_MIN) moves one MOT_SPOOL_TIME ramp step per
  // output towards MOT_SPIN_ARM / MOT_SPIN_MIN, so the motors reach MOT_SPIN_ARM and stay there
  for (int i = 1; i <= kRampSteps; ++i) {
    const MotorCommands c = m.output(kDt);
    const double expected = std::min(m.params().spin_arm, m.params().spin_min * i / kRampSteps);
    for (double pwm : c.pwm) EXPECT_NEAR(pwm, expected, 1e-12) << i;
  }
  EXPECT_EQ(m.spool_state(), SpoolState::GroundIdle);
  EXPECT_TRUE(all_limits(m.limits()));
  EXPECT_EQ(m.throttle_out(), 0.0);
}

TEST(Motors, SpoolUpTakesSpoolTimeAndLimitsThrottleMeanwhile) {
  Motors m;
  m.set_armed(true);
  m.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  m.set_throttle(1.0);
  m.output(kDt);  // ShutDown -> GroundIdle
  for (int i = 0; i < kRampSteps - 1; ++i) {
    m.output(kDt);
    EXPECT_EQ(m.spool_state(), SpoolState::GroundIdle) << i;
  }
  m.output(kDt);  // spin_arm reached
  EXPECT_EQ(m.spool_state(), SpoolState::SpoolingUp);
  double last = 0.0;
  for (int i = 1; i < kRampSteps; ++i) {
    m.output(kDt);
    EXPECT_EQ(m.spool_state(), SpoolState::SpoolingUp);
    // full throttle is held to the growing authority and flagged as the upper limit
    EXPECT_TRUE(m.limits().throttle_upper);
    EXPECT_DOUBLE_EQ(m.throttle_out(), static_cast<double>(i) / kRampSteps);
    EXPECT_GT(m.throttle_out(), last);
    last = m.throttle_out();
  }
  m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::ThrottleUnlimited);
}

TEST(Motors, SpoolUpEndsOnceTheAuthorityCoversTheThrottle) {
  // AP_MotorsMulticopter SPOOLING_UP: done when the ramped authority reaches the throttle demanded; a take-off
  // relaxes its throttle to zero while spooling, so it takes one step, not another MOT_SPOOL_TIME
  Motors m;
  m.set_armed(true);
  m.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  m.set_throttle(0.0);
  for (int i = 0; i <= kRampSteps; ++i) m.output(kDt);  // ShutDown -> GroundIdle -> MOT_SPIN_MIN
  ASSERT_EQ(m.spool_state(), SpoolState::SpoolingUp);
  m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::ThrottleUnlimited);
}

TEST(Motors, WithoutInterlockArmedMotorsStayShutDown) {
  Motors m;
  m.set_armed(true);
  m.set_interlock(false);
  m.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  m.set_throttle(0.8);
  for (int i = 0; i < 3 * kRampSteps; ++i) {
    for (double pwm : m.output(kDt).pwm) EXPECT_EQ(pwm, 0.0);
  }
  EXPECT_EQ(m.spool_state(), SpoolState::ShutDown);
  EXPECT_TRUE(all_limits(m.limits()));
  m.set_interlock(true);  // the spool starts from the beginning
  m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::GroundIdle);
}

TEST(Motors, SpoolDownReturnsToGroundIdleThenShutDown) {
  Motors m = spooled_motors();
  m.set_desired_spool(DesiredSpool::GroundIdle);
  m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::SpoolingDown);
  for (int i = 0; i < kRampSteps - 1; ++i) m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::SpoolingDown);
  m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::GroundIdle);
  // a ShutDown demand winds the idle spin down over the spool time before stopping
  m.set_desired_spool(DesiredSpool::ShutDown);
  for (int i = 0; i < kRampSteps - 1; ++i) m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::GroundIdle);
  m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::ShutDown);
}

TEST(Motors, SpoolingDownReversesOnNewDemand) {
  Motors m = spooled_motors();
  m.set_desired_spool(DesiredSpool::GroundIdle);
  m.output(kDt);
  m.output(kDt);
  ASSERT_EQ(m.spool_state(), SpoolState::SpoolingDown);
  m.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  m.output(kDt);
  EXPECT_EQ(m.spool_state(), SpoolState::SpoolingUp);
}

TEST(Motors, DisarmStopsImmediately) {
  Motors m = spooled_motors();
  m.set_throttle(0.5);
  m.set_armed(false);
  EXPECT_EQ(m.spool_state(), SpoolState::ShutDown);
  EXPECT_EQ(m.desired_spool(), DesiredSpool::ShutDown);
  for (double pwm : m.output(kDt).pwm) EXPECT_EQ(pwm, 0.0);
}

TEST(Motors, EvenThrottleGivesEqualOutputsInRange) {
  Motors m = spooled_motors();
  m.set_throttle(0.4);
  const MotorCommands c = m.output(kDt);
  const double expected = m.params().spin_min + (m.params().spin_max - m.params().spin_min) * m.thrust_to_command(0.4);
  for (double pwm : c.pwm) EXPECT_DOUBLE_EQ(pwm, expected);
  EXPECT_DOUBLE_EQ(m.throttle_out(), 0.4);
  EXPECT_FALSE(m.limits().throttle_lower || m.limits().throttle_upper || m.limits().roll_pitch || m.limits().yaw);
}

TEST(Motors, MixingSpeedsUpTheRightMotors) {
  Motors m = spooled_motors();
  m.set_throttle(0.5);
  m.set_roll_pitch_yaw(0.2, 0.0, 0.0);  // roll right: the left motor pushes harder
  MotorCommands c = m.output(kDt);
  EXPECT_GT(c.pwm[kLeft], c.pwm[kRight]);
  EXPECT_DOUBLE_EQ(c.pwm[kFront], c.pwm[kBack]);
  m.set_roll_pitch_yaw(0.0, 0.2, 0.0);  // pitch up: front motor harder
  c = m.output(kDt);
  EXPECT_GT(c.pwm[kFront], c.pwm[kBack]);
  EXPECT_DOUBLE_EQ(c.pwm[kLeft], c.pwm[kRight]);
  m.set_roll_pitch_yaw(0.0, 0.0, 0.2);  // yaw right: the counter-clockwise pair (right/left) harder
  c = m.output(kDt);
  EXPECT_GT(c.pwm[kRight], c.pwm[kFront]);
  EXPECT_DOUBLE_EQ(c.pwm[kRight], c.pwm[kLeft]);
  EXPECT_DOUBLE_EQ(c.pwm[kFront], c.pwm[kBack]);
}

TEST(Motors, PlusFrameMixGivesEachMotorHalfItsAxisDemand) {
  // AP_MotorsMatrix "+" factors (+-0.5 on one axis each): the written-out mix must give what the factor table does
  Motors m = spooled_motors();
  const MotorsParams& p = m.params();
  const auto pwm_of = [&](double t) { return p.spin_min + (p.spin_max - p.spin_min) * m.thrust_to_command(t); };
  m.set_throttle(0.5);
  m.set_roll_pitch_yaw(0.2, -0.12, 0.1);
  MotorCommands c = m.output(kDt);
  EXPECT_DOUBLE_EQ(c.pwm[kRight], pwm_of(0.5 - 0.1 + 0.05));
  EXPECT_DOUBLE_EQ(c.pwm[kLeft], pwm_of(0.5 + 0.1 + 0.05));
  EXPECT_DOUBLE_EQ(c.pwm[kFront], pwm_of(0.5 - 0.06 - 0.05));
  EXPECT_DOUBLE_EQ(c.pwm[kBack], pwm_of(0.5 + 0.06 - 0.05));
  EXPECT_FALSE(m.limits().roll_pitch);
  // roll and pitch alone beyond the output range: both scaled by 1 / max(|roll|, |pitch|), the larger one wins
  m.set_roll_pitch_yaw(-0.4, 1.6, 0.0);
  c = m.output(kDt);
  EXPECT_TRUE(m.limits().roll_pitch);
  EXPECT_NEAR(c.pwm[kFront], p.spin_max, 1e-12);
  EXPECT_NEAR(c.pwm[kBack], p.spin_min, 1e-12);
  EXPECT_DOUBLE_EQ(c.pwm[kRight], pwm_of(0.5 + 0.125));
  EXPECT_DOUBLE_EQ(c.pwm[kLeft], pwm_of(0.5 - 0.125));
}

TEST(Motors, NonFiniteDemandReachesEveryMotorAsTheMatrixMixes) {
  // the factor table's zero entries multiply a NaN or infinite demand into every motor (0 * inf is NaN)
  Motors m = spooled_motors();
  m.set_throttle(0.5);
  m.set_roll_pitch_yaw(0.1, std::numeric_limits<double>::quiet_NaN(), 0.0);
  for (double pwm : m.output(kDt).pwm) EXPECT_TRUE(std::isnan(pwm));
  EXPECT_FALSE(m.limits().roll_pitch);  // NaNs compare false: the range stays 0
  m.set_roll_pitch_yaw(std::numeric_limits<double>::infinity(), 0.1, 0.0);
  for (double pwm : m.output(kDt).pwm) EXPECT_TRUE(std::isnan(pwm));
  EXPECT_TRUE(m.limits().roll_pitch);  // an infinite range, scaled by 1 / inf
  m.set_roll_pitch_yaw(0.1, 0.1, 0.0);
  for (double pwm : m.output(kDt).pwm) EXPECT_FALSE(std::isnan(pwm));
}

TEST(Motors, ThrottleLimitsAreFlagged) {
  Motors m = spooled_motors();
  m.set_throttle(0.0);
  m.output(kDt);
  EXPECT_TRUE(m.limits().throttle_lower);
  EXPECT_FALSE(m.limits().throttle_upper);
  m.set_throttle(1.2);
  const MotorCommands c = m.output(kDt);
  EXPECT_TRUE(m.limits().throttle_upper);
  EXPECT_FALSE(m.limits().throttle_lower);
  for (double pwm : c.pwm) EXPECT_NEAR(pwm, m.params().spin_max, 1e-12);
}

TEST(Motors, AttitudeWinsOverThrottleAndOutputsStayInRange) {
  Motors m = spooled_motors();
  m.set_throttle(0.9);
  m.set_roll_pitch_yaw(3.0, 0.0, 0.0);
  const MotorCommands c = m.output(kDt);
  EXPECT_TRUE(m.limits().roll_pitch);
  EXPECT_TRUE(m.limits().throttle_upper);
  EXPECT_LT(m.throttle_out(), 0.9);  // throttle was given up to keep the roll authority
  for (double pwm : c.pwm) {
    EXPECT_GE(pwm, m.params().spin_min - 1e-12);
    EXPECT_LE(pwm, m.params().spin_max + 1e-12);
  }
  EXPECT_NEAR(c.pwm[kLeft], m.params().spin_max, 1e-12);
  EXPECT_NEAR(c.pwm[kRight], m.params().spin_min, 1e-12);
  EXPECT_DOUBLE_EQ(m.throttle_out(), 0.5);
}

TEST(Motors, YawIsCutToTheHeadroomLeft) {
  Motors m = spooled_motors();
  m.set_throttle(0.5);
  m.set_roll_pitch_yaw(0.0, 0.0, 0.1);
  m.output(kDt);
  EXPECT_FALSE(m.limits().yaw);
  m.set_roll_pitch_yaw(0.0, 0.0, 1.5);
  m.output(kDt);
  EXPECT_TRUE(m.limits().yaw);
  EXPECT_FALSE(m.limits().roll_pitch);
  // at 5 % throttle the clockwise pair has 0.1 of room, below MOT_YAW_HEADROOM (0.2): 0.2 passes, +-0.3 is cut to it
  m.set_throttle(0.05);
  m.set_roll_pitch_yaw(0.0, 0.0, 0.2);
  const MotorCommands at_headroom = m.output(kDt);
  EXPECT_FALSE(m.limits().yaw);
  for (const double yaw : {0.3, -0.3}) {
    m.set_roll_pitch_yaw(0.0, 0.0, yaw);
    const MotorCommands cut = m.output(kDt);
    EXPECT_TRUE(m.limits().yaw);
    // the cut demand mixes as +-0.2 would: the counter-clockwise pair (right/left) gets +-0.1
    EXPECT_DOUBLE_EQ(cut.pwm[kLeft] - cut.pwm[kFront], yaw > 0 ? at_headroom.pwm[kLeft] - at_headroom.pwm[kFront]
                                                               : at_headroom.pwm[kFront] - at_headroom.pwm[kLeft]);
  }
}

TEST(Motors, ThrustToCommandInvertsTheExpoCurve) {
  Motors m;
  const double e = m.params().thrust_expo;
  for (double t : {0.0, 0.1, 0.39, 0.7, 1.0}) {
    const double c = m.thrust_to_command(t);
    EXPECT_NEAR((1.0 - e) * c + e * c * c, t, 1e-12);
  }
  EXPECT_DOUBLE_EQ(m.thrust_to_command(2.0), 1.0);
  EXPECT_DOUBLE_EQ(m.thrust_to_command(-1.0), 0.0);
  m.params().thrust_expo = 0.0;
  EXPECT_DOUBLE_EQ(m.thrust_to_command(0.3), 0.3);
}

TEST(Motors, MixerGivesTheScalarMatrixMixersBits) {
  // finite demands of every size (within the output range, roll/pitch saturating, yaw cut, throttle pinned at
  // either end), signed zeros, and both expo settings; pwm, throttle out and every limit flag the reference's
  Motors m = spooled_motors();
  Lcg rng{0x2545F4914F6CDD1DULL};
  const auto uniform = [&](double lo, double hi) { return rng.uniform(lo, hi); };
  const double specials[] = {0.0, -0.0, 0.2, -0.2, 1.0, -1.0, 0.5};
  for (int i = 0; i < 200000; ++i) {
    const double scale = i % 4 == 0 ? 0.05 : (i % 4 == 1 ? 0.4 : (i % 4 == 2 ? 1.0 : 3.0));
    double roll = uniform(-scale, scale), pitch = uniform(-scale, scale), yaw = uniform(-scale, scale);
    double throttle = uniform(-0.2, 1.2);
    if (i % 7 == 0) roll = specials[(i / 7) % 7];
    if (i % 11 == 0) pitch = specials[(i / 11) % 7];
    if (i % 13 == 0) yaw = specials[(i / 13) % 7];
    if (i % 17 == 0) throttle = specials[(i / 17) % 7];
    m.params().thrust_expo = i % 10 == 0 ? 0.0 : 0.65;
    m.set_roll_pitch_yaw(roll, pitch, yaw);
    m.set_throttle(throttle);
    const MotorCommands c = m.output(kDt);
    const ReferenceMix r = reference_mix(m.params(), roll, pitch, yaw, throttle, 1.0);
    for (int k = 0; k < 4; ++k) ASSERT_TRUE(same_bits(c.pwm[k], r.pwm[k])) << i << " motor " << k;
    ASSERT_TRUE(same_bits(m.throttle_out(), r.throttle_out)) << i;
    ASSERT_EQ(m.limits().roll_pitch, r.limits.roll_pitch) << i;
    ASSERT_EQ(m.limits().yaw, r.limits.yaw) << i;
    ASSERT_EQ(m.limits().throttle_lower, r.limits.throttle_lower) << i;
    ASSERT_EQ(m.limits().throttle_upper, r.limits.throttle_upper) << i;
  }
}

// output_commands()'s AVX copy (cpu_copy.hpp; on a CPU without AVX, or a build without the copy, both sides run the
// baseline) against its baseline copy, output_commands_plain(): the same motors in every spool state, with demands of
// every size, signed zeros, infinities and NaN, give the same commands, throttle out and limits. A NaN output only
// has to be a NaN (a copy may pick the other operand's NaN of a commutative operation).
TEST(Motors, AvxCopyGivesTheBaselineCopysBits) {
  Lcg rng{0x9E3779B97F4A7C15ULL};
  const auto uniform = [&](double lo, double hi) { return rng.uniform(lo, hi); };
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double specials[] = {0.0, -0.0, 0.2, -0.2, 1.0, -1.0, inf, -inf, nan};
  const auto same = same_bits_or_both_nan;
  Motors m;
  m.set_armed(true);
  for (int i = 0; i < 200000; ++i) {
    // through every spool state: shut down, idle, spooling up, flying, spooling down, now and then disarmed
    const int phase = (i / 500) % 6;
    m.set_armed(phase != 5 || i % 500 > 10);
    m.set_desired_spool(phase == 0 ? DesiredSpool::ShutDown
                                   : (phase == 1 ? DesiredSpool::GroundIdle : DesiredSpool::ThrottleUnlimited));
    if (phase == 4) m.set_desired_spool(i % 500 < 250 ? DesiredSpool::GroundIdle : DesiredSpool::ThrottleUnlimited);
    const double scale = i % 4 == 0 ? 0.05 : (i % 4 == 1 ? 0.4 : (i % 4 == 2 ? 1.0 : 3.0));
    double roll = uniform(-scale, scale), pitch = uniform(-scale, scale), yaw = uniform(-scale, scale);
    double throttle = uniform(-0.2, 1.2);
    if (i % 7 == 0) roll = specials[(i / 7) % 9];
    if (i % 11 == 0) pitch = specials[(i / 11) % 9];
    if (i % 13 == 0) yaw = specials[(i / 13) % 9];
    if (i % 17 == 0) throttle = specials[(i / 17) % 9];
    m.params().thrust_expo = i % 10 == 0 ? 0.0 : 0.65;
    m.set_roll_pitch_yaw(roll, pitch, yaw);
    m.set_throttle(throttle);
    m.update_spool(kDt);
    Motors plain = m;
    const MotorCommands c = m.output_commands(), p = plain.output_commands_plain();
    for (int k = 0; k < 4; ++k) ASSERT_TRUE(same(c.pwm[k], p.pwm[k])) << i << " motor " << k;
    ASSERT_TRUE(same(m.throttle_out(), plain.throttle_out())) << i;
    ASSERT_EQ(m.limits().roll_pitch, plain.limits().roll_pitch) << i;
    ASSERT_EQ(m.limits().yaw, plain.limits().yaw) << i;
    ASSERT_EQ(m.limits().throttle_lower, plain.limits().throttle_lower) << i;
    ASSERT_EQ(m.limits().throttle_upper, plain.limits().throttle_upper) << i;
  }
}

}  // namespace
}  // namespace skyweave::autopilot
