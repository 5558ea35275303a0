// Attitude controller (AC_AttitudeControl_Multi shape): shaped Euler targets, ANGLE_MAX, ATC_SLEW_YAW, yaw wrap,
// rate-loop output direction and bounds, integrator freeze on motor limits, angle boost.
#include "control/attitude_controller.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "control/lanes.hpp"
#include "control/bits_test_support.hpp"
#include "control/shaping.hpp"

namespace skyweave::autopilot {
namespace {

using testing_bits::Lcg;
using testing_bits::same_bits;
using testing_bits::same_bits_or_both_nan;

// The controller as it was before its roll and pitch lanes went through lanes.hpp (scalar shaping per axis and a
// half-angle cache per angle): the identity tests compare the controller's bits against it.
class ScalarReference {
 public:
  explicit ScalarReference(const AttitudeParams& p = {}) : p_(p), rp_(p.rate_roll, p.rate_pitch), yaw_(p.rate_yaw) {}
  void reset_to(const QuadState& s) {
    target_ = euler_from_quaternion(s.attitude);
    rate_ = Vec3::Zero();
  }
  void input_yaw(double roll, double pitch, double yaw, bool slew, double dt) {
    const double p = 1.0 / std::max(p_.input_tc_s, 0.01);
    shape(0, clamp(roll, -p_.angle_max_rad, p_.angle_max_rad), p_.accel_roll_max_rad_s2, p, dt);
    shape(1, clamp(pitch, -p_.angle_max_rad, p_.angle_max_rad), p_.accel_pitch_max_rad_s2, p, dt);
    shape(2, yaw, p_.accel_yaw_max_rad_s2, p, dt);
    if (slew) rate_[2] = clamp(rate_[2], -p_.slew_yaw_rad_s, p_.slew_yaw_rad_s);
    target_ += rate_ * dt;
    target_[2] = wrap(target_[2]);
  }
  void input_yaw_rate(double roll, double pitch, double yaw_rate, double dt) {
    const double p = 1.0 / std::max(p_.input_tc_s, 0.01);
    shape(0, clamp(roll, -p_.angle_max_rad, p_.angle_max_rad), p_.accel_roll_max_rad_s2, p, dt);
    shape(1, clamp(pitch, -p_.angle_max_rad, p_.angle_max_rad), p_.accel_pitch_max_rad_s2, p, dt);
    const double max_delta = p_.accel_yaw_max_rad_s2 * dt;
    rate_[2] += clamp(yaw_rate - rate_[2], -max_delta, max_delta);
    target_ += rate_ * dt;
    target_[2] = wrap(target_[2]);
  }
  RateOutputs update(const QuadState& s, const MotorLimits& limits, double dt) {
    hr_.set(target_.x());
    hp_.set(target_.y());
    hy_.set(target_.z());
    const double chr = hr_.cos(), shr = hr_.sin(), chp = hp_.cos(), shp = hp_.sin(), chy = hy_.cos(), shy = hy_.sin();
    const Eigen::Quaterniond q_target(chr * chp * chy + shr * shp * shy, shr * chp * chy - chr * shp * shy,
                                      chr * shp * chy + shr * chp * shy, chr * chp * shy - shr * shp * chy);
    Eigen::Quaterniond q_err = s.attitude.conjugate() * q_target;
    if (q_err.w() < 0.0) q_err.coeffs() = -q_err.coeffs();
    const Vec3 err_body = 2.0 * q_err.vec();
    const double sr = 2.0 * shr * chr, cr = chr * chr - shr * shr;
    const double sp = 2.0 * shp * chp, cp = chp * chp - shp * shp;
    const Vec3& er = rate_;
    const Vec3 ff(er.x() - sp * er.z(), cr * er.y() + sr * cp * er.z(), -sr * er.y() + cr * cp * er.z());
    const Vec3 rt(ff.x() + p_.angle_p_roll * err_body.x(), ff.y() + p_.angle_p_pitch * err_body.y(),
                  ff.z() + p_.angle_p_yaw * err_body.z());
    const auto [roll, pitch] =
        rp_.update(rt.x(), rt.y(), s.gyro_body_rad_s.x(), s.gyro_body_rad_s.y(), dt, limits.roll_pitch);
    RateOutputs out;
    out.roll = clamp(roll, -1.0, 1.0);
    out.pitch = clamp(pitch, -1.0, 1.0);
    out.yaw = clamp(yaw_.update(rt.z(), s.gyro_body_rad_s.z(), dt, limits.yaw), -1.0, 1.0);
    return out;
  }
  const Vec3& target() const { return target_; }

 private:
  static double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }
  static double wrap(double a) {
    constexpr double kPi = 3.14159265358979323846;
    if (a >= -kPi && a < kPi) return a;
    a = std::fmod(a + kPi, 2.0 * kPi);
    if (a < 0.0) a += 2.0 * kPi;
    return a - kPi;
  }
  void shape(int axis, double desired, double accel_max, double p, double dt) {
    const double error = axis == 2 ? wrap(desired - target_[axis]) : desired - target_[axis];
    const double desired_rate = sqrt_controller(error, p, accel_max, dt);
    const double max_delta = accel_max * dt;
    rate_[axis] += clamp(desired_rate - rate_[axis], -max_delta, max_delta);
  }
  AttitudeParams p_;
  PidPair rp_;
  Pid yaw_;
  Vec3 target_ = Vec3::Zero(), rate_ = Vec3::Zero();
  HalfAngleSinCos hr_, hp_, hy_;
};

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

TEST(AttitudeLanes, SqrtControllerLanesGiveTheScalarBits) {
  // every branch: linear, square-root, zero and negative limits, zero and negative dt, zeros, NaNs and infinities
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double errors[] = {0.0, -0.0, 1e-9, -1e-9, 0.01, -0.02, 0.3, -0.7, 2.5, -4.0, 1e300, inf, -inf, nan};
  const double limits[] = {19.2, 4.7, 0.0, -1.0, 1e-12, inf, nan};
  const double gains[] = {6.666666666666667, 1.0, 100.0, 0.0, -2.0, nan, inf};
  const double dts[] = {0.0025, 0.02, 0.0, -0.0025, inf, nan};
  int cases = 0;
  for (double p : gains) {
    for (double dt : dts) {
      for (double ea : errors) {
        for (double eb : errors) {
          for (double la : limits) {
            const double lb = limits[(cases++) % 7];
            const lanes::V2 r = lanes::sqrt_controller(lanes::V2{ea, eb}, p, lanes::V2{la, lb}, dt);
            ASSERT_TRUE(same_bits(r[0], sqrt_controller(ea, p, la, dt))) << ea << " " << p << " " << la << " " << dt;
            ASSERT_TRUE(same_bits(r[1], sqrt_controller(eb, p, lb, dt))) << eb << " " << p << " " << lb << " " << dt;
          }
        }
      }
    }
  }
  Lcg rng;
  for (int i = 0; i < 100000; ++i) {
    const double ea = rng.uniform(-1.0, 1.0), eb = rng.uniform(-0.05, 0.05);
    const double la = rng.uniform(0.0, 30.0), lb = rng.uniform(-1.0, 30.0), p = rng.uniform(0.1, 20.0);
    const lanes::V2 r = lanes::sqrt_controller(lanes::V2{ea, eb}, p, lanes::V2{la, lb}, 0.0025);
    ASSERT_TRUE(same_bits(r[0], sqrt_controller(ea, p, la, 0.0025)));
    ASSERT_TRUE(same_bits(r[1], sqrt_controller(eb, p, lb, 0.0025)));
  }
}

TEST(AttitudeLanes, SeriesLanesAndHalfAnglePairGiveTheScalarBits) {
  Lcg rng;
  for (int i = 0; i < 100000; ++i) {
    const double a = rng.uniform(-kHalfAngleSeriesMaxRad, kHalfAngleSeriesMaxRad), b = rng.uniform(-0.3, 0.3);
    lanes::V2 s2, c2;
    series_sin_cos(lanes::V2{a, b}, s2, c2);  // the template on two lanes against it on one
    double sa, ca, sb, cb;
    series_sin_cos(a, sa, ca);
    series_sin_cos(b, sb, cb);
    ASSERT_TRUE(same_bits(s2[0], sa) && same_bits(c2[0], ca) && same_bits(s2[1], sb) && same_bits(c2[1], cb)) << a;
  }
  // the pair against two HalfAngleSinCos, in and out of the series' range, repeated and changing, signed zeros, NaN
  const double angles[] = {0.3, 0.3, -1.2, 1e-300, 0.0, -0.0, -0.0, 3.0, 3.0, -2.5, 1.5, 1.5000001, -1.6, NAN, 0.1};
  lanes::HalfAngleSinCosPair pair;
  HalfAngleSinCos ha, hb;
  for (double a : angles) {
    for (double b : angles) {
      pair.set(a, b);
      ha.set(a);
      hb.set(b);
      const lanes::V2 s = pair.sin(), c = pair.cos();
      const bool same = same_bits(s[0], ha.sin()) && same_bits(c[0], ha.cos()) && same_bits(s[1], hb.sin()) &&
                        same_bits(c[1], hb.cos());
      ASSERT_TRUE(same || (std::isnan(a) || std::isnan(b))) << a << " " << b;
      if (std::isnan(a)) {
        EXPECT_TRUE(std::isnan(s[0]) && std::isnan(c[0]));
      }
    }
  }
}

// A flight-like sequence (lean demands with steps, saturation and holds, heading steps across pi, yaw-rate input,
// a wobbling measured attitude and gyro, motor limits coming and going): every output and target the same bits as
// the scalar controller's.
TEST(AttitudeLanes, ControllerGivesTheScalarControllersBits) {
  AttitudeController a;
  ScalarReference ref;
  QuadState s = level_state(0.4);
  a.reset_to(s);
  ref.reset_to(s);
  Lcg rng;
  double roll = 0.0, pitch = 0.0, yaw = 0.4;
  for (int i = 0; i < 40000; ++i) {
    const int phase = (i / 500) % 8;
    if (i % 37 == 0 && phase != 3) {  // (phase 3 holds every input still)
      roll = rng.uniform(-0.8, 0.8);
      pitch = rng.uniform(-0.8, 0.8);
    }
    if (i % 211 == 0 && phase != 3) yaw = rng.uniform(-3.2, 3.2);
    if (phase == 5) roll = pitch = 0.0;
    if (phase == 4 || phase == 6) {
      const double yaw_rate = phase == 4 ? rng.uniform(-1.0, 1.0) : 0.0;
      a.input_euler_angle_roll_pitch_euler_rate_yaw(roll, pitch, yaw_rate, kDt);
      ref.input_yaw_rate(roll, pitch, yaw_rate, kDt);
    } else {
      a.input_euler_angle_roll_pitch_yaw(roll, pitch, yaw, phase != 2, kDt);
      ref.input_yaw(roll, pitch, yaw, phase != 2, kDt);
    }
    ASSERT_TRUE(same_bits(a.target_roll_rad(), ref.target().x()) && same_bits(a.target_pitch_rad(), ref.target().y()) &&
                same_bits(a.target_yaw_rad(), ref.target().z()))
        << i;
    if (phase != 3) {
      s.attitude = quaternion_from_euler(ref.target().x() + rng.uniform(-0.05, 0.05),
                                         ref.target().y() + rng.uniform(-0.05, 0.05), ref.target().z());
      s.gyro_body_rad_s = Vec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-0.3, 0.3));
    }
    MotorLimits limits;
    limits.roll_pitch = i % 13 == 0;
    limits.yaw = i % 17 == 0;
    const RateOutputs out = a.update(s, limits, kDt);
    const RateOutputs expected = ref.update(s, limits, kDt);
    ASSERT_TRUE(same_bits(out.roll, expected.roll) && same_bits(out.pitch, expected.pitch) &&
                same_bits(out.yaw, expected.yaw))
        << i;
    if (i % 5000 == 4999) {  // a reset, as at mode entry
      a.reset_to(s);
      ref.reset_to(s);
    }
  }
}

// The AVX copies of update() and input_euler_angle_roll_pitch_yaw() (cpu_copy.hpp; on a CPU without AVX, or a
// build without the copy, both sides run the baseline) against the baseline copies, the *_plain forms: two
// controllers driven in lockstep with the same inputs give the same bits at every step. NaN inputs only have to give
// a NaN for a NaN (the copies may pick the other operand's NaN of a commutative operation).

void expect_same_controllers(const AttitudeController& fast, const AttitudeController& plain, const RateOutputs& f,
                             const RateOutputs& p) {
  EXPECT_TRUE(same_bits_or_both_nan(f.roll, p.roll) && same_bits_or_both_nan(f.pitch, p.pitch) && same_bits_or_both_nan(f.yaw, p.yaw));
  EXPECT_TRUE(same_bits_or_both_nan(fast.target_roll_rad(), plain.target_roll_rad()) &&
              same_bits_or_both_nan(fast.target_pitch_rad(), plain.target_pitch_rad()) &&
              same_bits_or_both_nan(fast.target_yaw_rad(), plain.target_yaw_rad()));
  EXPECT_EQ(fast.rate_reset_pending(), plain.rate_reset_pending());
}

TEST(AttitudeCopies, AvxCopiesGiveTheBaselineBitsForRandomInputs) {
  Lcg rng;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double dts[] = {kDt, kDt, kDt, 0.05, 1.0 / 1200, 0.0, -kDt};  // the odd ones take the PIDs' slow path
  AttitudeController fast, plain;
  for (int i = 0; i < 60000; ++i) {
    if (i % 400 == 0) {  // a fresh pair from a random attitude, sometimes with other gains or angle limits
      AttitudeParams params;
      if (i % 1200 == 400) params.angle_max_rad = rng.uniform(0.1, 1.4);
      if (i % 1200 == 800) params.input_tc_s = rng.uniform(0.0, 0.5);
      fast = AttitudeController(params);
      QuadState s;
      s.attitude = quaternion_from_euler(rng.uniform(-3.2, 3.2), rng.uniform(-1.5, 1.5), rng.uniform(-3.2, 3.2));
      fast.reset_to(s);
      plain = fast;
    }
    if (i % 997 == 0) {
      const PidGains g{rng.uniform(0.0, 0.3), rng.uniform(0.0, 0.3), rng.uniform(0.0, 0.01), rng.uniform(0.0, 0.1),
                       rng.uniform(0.0, 1.0), rng.uniform(0.0, 30.0), rng.uniform(0.0, 30.0)};
      fast.set_rate_gains(g, g, g);
      plain.set_rate_gains(g, g, g);
    }
    if (i % 613 == 0) {
      fast.reset_rate_integrators();
      plain.reset_rate_integrators();
    }
    const double dt = dts[i % 7];
    // lean demands within and beyond ANGLE_MAX, headings across pi and far beyond it (the fmod branch)
    double roll = rng.uniform(-1.2, 1.2), pitch = rng.uniform(-1.2, 1.2);
    double yaw = i % 50 == 0 ? rng.uniform(-40.0, 40.0) : rng.uniform(-3.3, 3.3);
    if (i % 101 == 0) roll = -0.0;
    if (i % 103 == 0) yaw = 0.0;
    if (i % 4001 == 0) pitch = nan;
    const bool slew_yaw = i % 3 != 0;
    fast.input_euler_angle_roll_pitch_yaw(roll, pitch, yaw, slew_yaw, dt);
    plain.input_euler_angle_roll_pitch_yaw_plain(roll, pitch, yaw, slew_yaw, dt);
    QuadState s;
    s.attitude = quaternion_from_euler(rng.uniform(-3.2, 3.2), rng.uniform(-1.5, 1.5), rng.uniform(-3.2, 3.2));
    if (i % 5 == 0) s.attitude.coeffs() *= 1.0 + 1e-9 * rng.uniform(-1.0, 1.0);
    s.gyro_body_rad_s = Vec3(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 2.0));
    if (i % 4003 == 0) s.gyro_body_rad_s.y() = nan;
    MotorLimits limits;
    limits.roll_pitch = i % 13 == 0;
    limits.yaw = i % 17 == 0;
    const RateOutputs f = fast.update(s, limits, dt);
    const RateOutputs p = plain.update_plain(s, limits, dt);
    expect_same_controllers(fast, plain, f, p);
    if (HasFailure()) FAIL() << "step " << i;
  }
}

}  // namespace
}  // namespace skyweave::autopilot
