#include "control/motors.hpp"

#include <algorithm>
#include <cmath>

#include "control/lanes.hpp"

namespace skyweave::autopilot {
namespace {

// "+" frame factors, normalised to +-0.5 as ArduPilot does: M1 right, M2 left, M3 front, M4 back
constexpr std::array<double, 4> kRollFactor{-0.5, 0.5, 0.0, 0.0};
constexpr std::array<double, 4> kPitchFactor{0.0, 0.0, 0.5, -0.5};
constexpr std::array<double, 4> kYawFactor{0.5, 0.5, -0.5, -0.5};  // CCW +, CW -
constexpr double kYawHeadroom = 0.2;  // MOT_YAW_HEADROOM 200

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// The expo curve's inverse (1 - e) c + e c^2 = t with its thrust-independent terms worked out once per output().
struct ExpoInverse {
  explicit ExpoInverse(double e) : linear(e <= 0.0), b(1.0 - e), b2(b * b), e4(4.0 * e), e2(2.0 * e) {}
  /// t in [0, 1].
  double operator()(double t) const { return linear ? t : (-b + std::sqrt(b2 + e4 * t)) / e2; }
  bool linear;
  double b, b2, e4, e2;
};

// AP_MotorsMatrix's roll/pitch mix as the factor table has it; returns the range max - min over {0, rp}.
[[gnu::cold, gnu::noinline]] double mix_matrix(double roll, double pitch, std::array<double, 4>& rp) {
  double rp_low = 0.0, rp_high = 0.0;
  for (int i = 0; i < 4; ++i) {
    rp[i] = roll * kRollFactor[i] + pitch * kPitchFactor[i];
    rp_low = std::min(rp_low, rp[i]);
    rp_high = std::max(rp_high, rp[i]);
  }
  return rp_high - rp_low;
}

}  // namespace

void Motors::set_armed(bool armed) {
  armed_ = armed;
  if (!armed) {
    desired_ = DesiredSpool::ShutDown;
    state_ = SpoolState::ShutDown;
    spin_up_ratio_ = 0.0;
    throttle_thrust_max_ = 0.0;
  }
}

double Motors::thrust_to_command(double t) const { return ExpoInverse(params_.thrust_expo)(clamp(t, 0.0, 1.0)); }

// The mixer's stages are forced inline into output_commands(), their one caller (issue 12): as calls they cost more
// than their arithmetic, and the four-motor arrays went through memory between them.

void Motors::update_spool(double dt_s) {
  // AP_MotorsMulticopter::output_logic: one ramp step per MOT_SPOOL_TIME
  // (worked out only in the states that ramp: ThrottleUnlimited, the flying one, does not)
  const auto step = [&] { return params_.spool_time_s > 0.0 ? dt_s / params_.spool_time_s : 1.0; };
  if (!armed_ || !interlock_) {
    state_ = SpoolState::ShutDown;
    spin_up_ratio_ = 0.0;
    throttle_thrust_max_ = 0.0;
    return;
  }
  switch (state_) {
    case SpoolState::ShutDown:
      spin_up_ratio_ = 0.0;
      throttle_thrust_max_ = 0.0;
      if (desired_ != DesiredSpool::ShutDown) state_ = SpoolState::GroundIdle;
      break;
    case SpoolState::GroundIdle:
      throttle_thrust_max_ = 0.0;
      if (desired_ == DesiredSpool::ShutDown) {
        spin_up_ratio_ -= step();
        if (spin_up_ratio_ <= 0.0) {
          spin_up_ratio_ = 0.0;
          state_ = SpoolState::ShutDown;
        }
      } else if (desired_ == DesiredSpool::ThrottleUnlimited) {
        // up to MOT_SPIN_MIN, then the throttle authority ramps (SpoolingUp)
        spin_up_ratio_ = std::min(1.0, spin_up_ratio_ + step());
        if (spin_up_ratio_ >= 1.0) state_ = SpoolState::SpoolingUp;
      } else {
        // idle at MOT_SPIN_ARM
        const double idle = params_.spin_min > 0.0 ? params_.spin_arm / params_.spin_min : 0.0;
        spin_up_ratio_ += clamp(idle - spin_up_ratio_, -step(), step());
      }
      break;
    case SpoolState::SpoolingUp:
      if (desired_ != DesiredSpool::ThrottleUnlimited) {
        state_ = SpoolState::SpoolingDown;
        break;
      }
      spin_up_ratio_ = 1.0;
      throttle_thrust_max_ += step();
      // done once the authority covers the throttle demanded: with the take-off's relaxed (zero) throttle that is
      // the first step, so lift-off waits for MOT_SPOOL_TIME once, not twice
      if (throttle_thrust_max_ >= std::min(throttle_in_, 1.0)) {
        throttle_thrust_max_ = 1.0;
        state_ = SpoolState::ThrottleUnlimited;
      }
      break;
    case SpoolState::ThrottleUnlimited:
      throttle_thrust_max_ = 1.0;
      if (desired_ != DesiredSpool::ThrottleUnlimited) state_ = SpoolState::SpoolingDown;
      break;
    case SpoolState::SpoolingDown:
      if (desired_ == DesiredSpool::ThrottleUnlimited) {
        state_ = SpoolState::SpoolingUp;
        break;
      }
      throttle_thrust_max_ -= step();
      if (throttle_thrust_max_ <= 0.0) {
        throttle_thrust_max_ = 0.0;
        state_ = SpoolState::GroundIdle;
      }
      break;
  }
}

[[gnu::always_inline]] inline double Motors::limit_throttle() {
  double throttle = throttle_in_;
  if (throttle <= 0.0) {
    throttle = 0.0;
    limits_.throttle_lower = true;
  }
  // while spooling the authority grows from 0 to 1 (throttle_thrust_max_)
  if (throttle >= throttle_thrust_max_) {
    throttle = throttle_thrust_max_;
    limits_.throttle_upper = true;
  }
  return throttle;
}

[[gnu::always_inline]] inline Motors::Lanes Motors::mix_roll_pitch() {
  // roll and pitch first; scale down when they alone exceed the output range.
  // The "+" frame's products written out (issue 12): each motor has one factor of +-0.5 and one of 0, so for finite
  // demands roll * kRollFactor[i] + pitch * kPitchFactor[i] is +-(demand / 2) exactly (the added 0 * demand only
  // changes the sign of a zero, which the throttle added in fit_outputs removes), and the range max - min over
  // {0, rp} is twice the larger half-demand. Non-finite demands take the matrix form (its 0 * inf and 0 * NaN).
  const double r = roll_ * 0.5, p = pitch_ * 0.5;
  Lanes rp{V2{-r, r}, V2{p, -p}};
  double rp_range;
  if (std::isfinite(r + p)) {  // (finite halves never sum to an infinity)
    const double half_range = std::max(std::fabs(r), std::fabs(p));
    rp_range = half_range + half_range;
  } else {
    std::array<double, 4> m{};
    rp_range = mix_matrix(roll_, pitch_, m);
    rp = Lanes{V2{m[0], m[1]}, V2{m[2], m[3]}};
  }
  if (rp_range > 1.0) {
    const double s = 1.0 / rp_range;
    rp.m01 *= s;
    rp.m23 *= s;
    limits_.roll_pitch = true;
  }
  return rp;
}

[[gnu::always_inline]] inline double Motors::limit_yaw(const Lanes& rp, double throttle) {
  // yaw gets what headroom is left around the best throttle for attitude control, at least MOT_YAW_HEADROOM
  // a demand within MOT_YAW_HEADROOM (the usual one) always fits: the allowance below is never smaller (or a NaN)
  if (!(std::fabs(yaw_) > kYawHeadroom)) return yaw_;
  const double thr_best = std::min(0.5, throttle);
  const std::array<double, 4> rp4{rp.m01[0], rp.m01[1], rp.m23[0], rp.m23[1]};
  double yaw_allowed = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double room = (yaw_ * kYawFactor[i] > 0.0) ? 1.0 - (thr_best + rp4[i]) : thr_best + rp4[i];
    yaw_allowed = std::min(yaw_allowed, std::max(room, 0.0) / 0.5);
  }
  yaw_allowed = std::max(yaw_allowed, kYawHeadroom);
  if (!(std::fabs(yaw_) > yaw_allowed)) return yaw_;  // (NaN demands pass through unchanged)
  limits_.yaw = true;
  return std::copysign(yaw_allowed, yaw_);
}

[[gnu::always_inline]] inline Motors::Lanes Motors::fit_outputs(const Lanes& rp, double yaw, double throttle) {
  // rp[i] + yaw * kYawFactor[i] with the factors' +-0.5 written out (x * -0.5 is -(x * 0.5) exactly)
  const V2 y = lanes::splat(yaw * 0.5);
  Lanes out{rp.m01 + y, rp.m23 - y};
  // The lowest and highest motor, together with 1 and -1 (NaN outputs compare false, so they are passed over). The
  // scalar loop's order only decides which zero, 0 or -0, comes out when the extreme is a zero, and no use below
  // tells them apart: thr + low and thr + high are compared only, thr = -low is taken only for low < 0 (thr >= 0),
  // thr = 1 - high only for high > 0 (thr <= 1), and the scaled range is nonzero.
  const V2 low2 = lanes::min(lanes::min(lanes::splat(1.0), out.m01), out.m23);
  const V2 high2 = lanes::max(lanes::max(lanes::splat(-1.0), out.m01), out.m23);
  double low = std::min(low2[0], low2[1]);
  double high = std::max(high2[0], high2[1]);
  // shift throttle so attitude demands fit in [0, 1]; attitude wins over throttle
  if (high - low > 1.0) {
    const double s = 1.0 / (high - low);
    out.m01 *= s;
    out.m23 *= s;
    low *= s;
    high *= s;
    limits_.roll_pitch = true;
    limits_.yaw = true;
  }
  double thr = throttle;
  if (thr + low < 0.0) thr = -low;
  if (thr + high > 1.0) {
    thr = 1.0 - high;
    limits_.throttle_upper = true;
  }
  const V2 t = lanes::splat(thr), zero = lanes::splat(0.0), one = lanes::splat(1.0);
  out.m01 = lanes::clamp(out.m01 + t, zero, one);
  out.m23 = lanes::clamp(out.m23 + t, zero, one);
  throttle_out_ = thr;
  return out;
}

[[gnu::always_inline]] inline Motors::Lanes Motors::mix() {
  limits_ = MotorLimits{};
  const double throttle = limit_throttle();
  const Lanes rp = mix_roll_pitch();
  const double yaw = limit_yaw(rp, throttle);
  return fit_outputs(rp, yaw, throttle);
}

[[gnu::always_inline]] inline MotorCommands Motors::output_commands_body() {
  MotorCommands cmd;
  switch (state_) {
    case SpoolState::ShutDown:
      limits_ = MotorLimits{true, true, true, true};
      throttle_out_ = 0.0;
      cmd.pwm.fill(0.0);
      break;
    case SpoolState::GroundIdle:
      limits_ = MotorLimits{true, true, true, true};
      throttle_out_ = 0.0;
      cmd.pwm.fill(params_.spin_min * spin_up_ratio_);
      break;
    default: {
      const Lanes thrust = mix();
      const double span = params_.spin_max - params_.spin_min;
      // the mixer's outputs are already within [0, 1] (fit_outputs), so thrust_to_command's clamp is left out;
      // ExpoInverse's arithmetic on two motors per lane pair: the same correctly rounded operations
      const ExpoInverse command(params_.thrust_expo);
      const auto pwm_of = [&](V2 t) {
        const V2 c = command.linear ? t : (-command.b + lanes::sqrt(command.b2 + command.e4 * t)) / command.e2;
        return params_.spin_min + span * c;
      };
      const V2 pwm01 = pwm_of(thrust.m01), pwm23 = pwm_of(thrust.m23);
      cmd.pwm = {pwm01[0], pwm01[1], pwm23[0], pwm23[1]};
      break;
    }
  }
  return cmd;
}

// The copies of output_commands() (cpu_copy.hpp; the header picks one): out of line, each with the inline stages
[[gnu::noinline]] MotorCommands Motors::output_commands_plain() { return output_commands_body(); }
#if defined(SKYWEAVE_AVX_COPY)
[[SKYWEAVE_AVX_COPY_ATTRIBUTES]] MotorCommands Motors::output_commands_avx() { return output_commands_body(); }
#endif

}  // namespace skyweave::autopilot
