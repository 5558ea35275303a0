#include "control/attitude_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "control/lanes.hpp"
#include "control/shaping.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap_pi(double a) {
  if (a >= -kPi && a < kPi) return a;  // the usual case: no fmod, and the angle comes back unrounded
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

}  // namespace

void AttitudeController::reset_to(const QuadState& s) {
  // the modes reset every loop on the ground, where the attitude is the same levelled one loop after loop: its Euler
  // angles (two atan2, an asin) are a pure function of its bits
  if (std::memcmp(s.attitude.coeffs().data(), reset_from_.coeffs().data(), 4 * sizeof(double)) != 0) {
    reset_from_ = s.attitude;
    reset_euler_ = euler_from_quaternion(s.attitude);
  }
  target_euler_ = reset_euler_;
  target_euler_rate_ = Vec3::Zero();
}

void AttitudeController::reset_rate_integrators() {
  rate_roll_pitch_.reset();
  rate_yaw_.reset();
}

// inlined into its caller (issue 12: the call cost a fifth of it); p_inv_s is 1 / ATC_INPUT_TC (at least 0.01 s)
[[gnu::always_inline]] inline void AttitudeController::shape_yaw(double desired_yaw_rad, double p_inv_s,
                                                                 double dt_s) {
  // angular velocity that closes the error with limited angular acceleration, reached at no more than accel_max
  const double accel_max = params_.accel_yaw_max_rad_s2;
  const double error = wrap_pi(desired_yaw_rad - target_euler_.z());
  const double desired_rate = sqrt_controller(error, p_inv_s, accel_max, dt_s);
  const double max_delta = accel_max * dt_s;
  target_euler_rate_.z() += clamp(desired_rate - target_euler_rate_.z(), -max_delta, max_delta);
}

double AttitudeController::input_p() const { return 1.0 / std::max(params_.input_tc_s, 0.01); }

// shape_yaw's arithmetic (without the wrap) for roll and pitch at once, one lane each (lanes.hpp: the same operations,
// so the same bits); the lean targets are first held to ANGLE_MAX. Inlined into its two callers.
[[gnu::always_inline]] inline void AttitudeController::shape_roll_pitch(double roll_rad, double pitch_rad,
                                                                        double p_inv_s, double dt_s) {
  using lanes::V2;
  const double lim = params_.angle_max_rad;
  const V2 desired = lanes::clamp(V2{roll_rad, pitch_rad}, lanes::splat(-lim), lanes::splat(lim));
  const V2 accel_max{params_.accel_roll_max_rad_s2, params_.accel_pitch_max_rad_s2};
  const V2 error = desired - V2{target_euler_.x(), target_euler_.y()};
  const V2 desired_rate = lanes::sqrt_controller(error, p_inv_s, accel_max, dt_s);
  const V2 max_delta = accel_max * dt_s;
  const V2 rate{target_euler_rate_.x(), target_euler_rate_.y()};
  const V2 new_rate = rate + lanes::clamp(desired_rate - rate, -max_delta, max_delta);
  target_euler_rate_.x() = new_rate[0];
  target_euler_rate_.y() = new_rate[1];
}

[[gnu::always_inline]] inline void AttitudeController::input_euler_angle_roll_pitch_yaw_body(
    double roll_rad, double pitch_rad, double yaw_rad, bool slew_yaw, double dt_s) {
  const double p = input_p();
  shape_roll_pitch(roll_rad, pitch_rad, p, dt_s);
  shape_yaw(yaw_rad, p, dt_s);
  if (slew_yaw) {
    target_euler_rate_[2] = clamp(target_euler_rate_[2], -params_.slew_yaw_rad_s, params_.slew_yaw_rad_s);
  }
  target_euler_ += target_euler_rate_ * dt_s;
  target_euler_[2] = wrap_pi(target_euler_[2]);
}

void AttitudeController::input_euler_angle_roll_pitch_euler_rate_yaw(double roll_rad, double pitch_rad,
                                                                     double yaw_rate_rad_s, double dt_s) {
  shape_roll_pitch(roll_rad, pitch_rad, input_p(), dt_s);
  const double max_delta = params_.accel_yaw_max_rad_s2 * dt_s;
  target_euler_rate_[2] += clamp(yaw_rate_rad_s - target_euler_rate_[2], -max_delta, max_delta);
  target_euler_ += target_euler_rate_ * dt_s;
  target_euler_[2] = wrap_pi(target_euler_[2]);
}

[[gnu::always_inline]] inline RateOutputs AttitudeController::update_body(const QuadState& s,
                                                                           const MotorLimits& limits, double dt_s) {
  // attitude error as a body-frame rotation vector (small-angle exact enough for 30 deg leans)
  // (quaternion_from_euler written out: its half-angle sines and cosines also give the full angles' below)
  half_roll_pitch_.set(target_euler_.x(), target_euler_.y());
  half_yaw_.set(target_euler_.z());
  const lanes::V2 half_cos = half_roll_pitch_.cos(), half_sin = half_roll_pitch_.sin();
  const double chr = half_cos[0], shr = half_sin[0];
  const double chp = half_cos[1], shp = half_sin[1];
  const double chy = half_yaw_.cos(), shy = half_yaw_.sin();
  const Eigen::Quaterniond q_target(chr * chp * chy + shr * shp * shy, shr * chp * chy - chr * shp * shy,
                                    chr * shp * chy + shr * chp * shy, chr * chp * shy - shr * shp * chy);
  Eigen::Quaterniond q_err = s.attitude.conjugate() * q_target;
  if (q_err.w() < 0.0) q_err.coeffs() = -q_err.coeffs();
  const Vec3 err_body = 2.0 * q_err.vec();

  // Euler-rate feed-forward converted to body rates at the target attitude
  // sin a = 2 sin(a/2) cos(a/2), cos a = cos^2(a/2) - sin^2(a/2): two sincos fewer per step
  const double sr = 2.0 * shr * chr, cr = chr * chr - shr * shr;
  const double sp = 2.0 * shp * chp, cp = chp * chp - shp * shp;
  const Vec3& er = target_euler_rate_;
  const Vec3 ff_body(er.x() - sp * er.z(), cr * er.y() + sr * cp * er.z(), -sr * er.y() + cr * cp * er.z());

  const Vec3 rate_target(ff_body.x() + params_.angle_p_roll * err_body.x(),
                         ff_body.y() + params_.angle_p_pitch * err_body.y(),
                         ff_body.z() + params_.angle_p_yaw * err_body.z());
  const Vec3& gyro = s.gyro_body_rad_s;
  RateOutputs out;
  const auto [roll, pitch] =
      rate_roll_pitch_.update(rate_target.x(), rate_target.y(), gyro.x(), gyro.y(), dt_s, limits.roll_pitch);
  out.roll = roll;
  out.pitch = pitch;
  out.yaw = rate_yaw_.update(rate_target.z(), gyro.z(), dt_s, limits.yaw);
  out.roll = clamp(out.roll, -1.0, 1.0);
  out.pitch = clamp(out.pitch, -1.0, 1.0);
  out.yaw = clamp(out.yaw, -1.0, 1.0);
  return out;
}

// The copies of the two bodies (cpu_copy.hpp; the header picks one): out of line, each with its inline helpers
[[gnu::noinline]] void AttitudeController::input_euler_angle_roll_pitch_yaw_plain(double roll_rad, double pitch_rad,
                                                                                  double yaw_rad, bool slew_yaw,
                                                                                  double dt_s) {
  input_euler_angle_roll_pitch_yaw_body(roll_rad, pitch_rad, yaw_rad, slew_yaw, dt_s);
}
[[gnu::noinline]] RateOutputs AttitudeController::update_plain(const QuadState& s, const MotorLimits& limits,
                                                               double dt_s) {
  return update_body(s, limits, dt_s);
}
#if defined(SKYWEAVE_AVX_COPY)
[[SKYWEAVE_AVX_COPY_ATTRIBUTES]] void AttitudeController::input_euler_angle_roll_pitch_yaw_avx(
    double roll_rad, double pitch_rad, double yaw_rad, bool slew_yaw, double dt_s) {
  input_euler_angle_roll_pitch_yaw_body(roll_rad, pitch_rad, yaw_rad, slew_yaw, dt_s);
}
[[SKYWEAVE_AVX_COPY_ATTRIBUTES]] RateOutputs AttitudeController::update_avx(const QuadState& s,
                                                                           const MotorLimits& limits, double dt_s) {
  return update_body(s, limits, dt_s);
}
#endif

double AttitudeController::boosted_throttle(double throttle, const QuadState& s) {
  // cos(tilt) is the NED z component of the body z axis: the rotation matrix's (2,2), 1 - 2x^2 - 2y^2, with the
  // operations of Eigen's Quaternion::toRotationMatrix (same bits) and none of the other eight entries
  const Eigen::Quaterniond& q = s.attitude;
  const double cos_tilt = 1.0 - ((2.0 * q.x()) * q.x() + (2.0 * q.y()) * q.y());
  const double inverted_factor = clamp(2.0 * cos_tilt, 0.0, 1.0);
  const double boost = 1.0 / clamp(cos_tilt, 0.5, 1.0);
  return throttle * inverted_factor * boost;
}

}  // namespace skyweave::autopilot
