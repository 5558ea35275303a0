#pragma once
// Attitude control after ArduPilot AC_AttitudeControl_Multi: the Euler target is shaped (sqrt controller with
// ATC_INPUT_TC and angular-acceleration limits), the attitude error (quaternion) goes through an angle P to a
// body-rate target, and rate PIDs give normalised roll/pitch/yaw thrust demands for the motor mixer.
// Angles in radians, NED/FRD. Pure: dt is passed in.
#include <Eigen/Geometry>

#include "control/half_angle.hpp"
#include "control/lanes.hpp"
#include "control/motors.hpp"
#include "control/pid.hpp"
#include "cpu_copy.hpp"
#include "dynamics/quad_dynamics.hpp"

namespace skyweave::autopilot {

struct AttitudeParams {
  double angle_p_roll = 4.5, angle_p_pitch = 4.5, angle_p_yaw = 4.5;      // ATC_ANG_*_P
  PidGains rate_roll{0.135, 0.135, 0.0036, 0.0, 0.5, 0.0, 20.0};          // ATC_RAT_RLL_*
  PidGains rate_pitch{0.135, 0.135, 0.0036, 0.0, 0.5, 0.0, 20.0};         // ATC_RAT_PIT_*
  PidGains rate_yaw{0.18, 0.018, 0.0, 0.0, 0.5, 2.5, 0.0};                // ATC_RAT_YAW_*
  double input_tc_s = 0.15;                                               // ATC_INPUT_TC
  double accel_roll_max_rad_s2 = 1100.0 * 3.14159265358979323846 / 180.0;   // ATC_ACCEL_R_MAX 110000 cdeg/s^2
  double accel_pitch_max_rad_s2 = 1100.0 * 3.14159265358979323846 / 180.0;  // ATC_ACCEL_P_MAX
  double accel_yaw_max_rad_s2 = 270.0 * 3.14159265358979323846 / 180.0;     // ATC_ACCEL_Y_MAX 27000
  double slew_yaw_rad_s = 60.0 * 3.14159265358979323846 / 180.0;            // ATC_SLEW_YAW 6000 cdeg/s
  double angle_max_rad = 30.0 * 3.14159265358979323846 / 180.0;             // ANGLE_MAX 3000 cdeg
};

/// Normalised thrust demands for Motors::set_roll_pitch_yaw.
struct RateOutputs {
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
};

class AttitudeController {
 public:
  explicit AttitudeController(const AttitudeParams& params = {})
      : params_(params), rate_roll_pitch_(params.rate_roll, params.rate_pitch), rate_yaw_(params.rate_yaw) {}

  /// Sets the target to the current attitude with zero rates (used on the ground and at mode entry).
  void reset_to(const QuadState& s);
  /// Replaces the rate PID gains (integrators are kept).
  void set_rate_gains(const PidGains& roll, const PidGains& pitch, const PidGains& yaw) {
    rate_roll_pitch_.set_gains(roll, pitch);
    rate_yaw_.set_gains(yaw);
  }
  /// Zeroes the rate integrators (ArduPilot's "relax" while landed).
  void reset_rate_integrators();
  /// Every rate PID reset since the last update() (the modes reset them every loop on the ground).
  bool rate_reset_pending() const {
    return rate_roll_pitch_.reset_pending() && rate_yaw_.reset_pending();
  }

  /// Roll/pitch angle targets plus a heading target; the heading is slewed at ATC_SLEW_YAW when `slew_yaw`.
  // The two hottest functions (with update()) run from a copy compiled for AVX on CPUs that have it (cpu_copy.hpp:
  // the same source and bits, a fifth fewer instructions), picked here so that the caller jumps straight to it.
  void input_euler_angle_roll_pitch_yaw(double roll_rad, double pitch_rad, double yaw_rad, bool slew_yaw, double dt_s) {
    SKYWEAVE_CALL_CPU_COPY(input_euler_angle_roll_pitch_yaw_avx, input_euler_angle_roll_pitch_yaw_plain, roll_rad,
                           pitch_rad, yaw_rad, slew_yaw, dt_s);
  }
  /// Roll/pitch angle targets plus a heading rate (pilot yaw stick, CONDITION_YAW rate).
  void input_euler_angle_roll_pitch_euler_rate_yaw(double roll_rad, double pitch_rad, double yaw_rate_rad_s, double dt_s);

  /// Runs the angle and rate loops against the measured state; `limits` freeze integrators when saturated.
  RateOutputs update(const QuadState& s, const MotorLimits& limits, double dt_s) {
    SKYWEAVE_CALL_CPU_COPY(update_avx, update_plain, s, limits, dt_s);
  }

  /// update() and input_euler_angle_roll_pitch_yaw() in the build's baseline instructions (SSE2 on x86-64): the
  /// reference their AVX copies must match bit for bit (attitude_controller_test.cpp).
  RateOutputs update_plain(const QuadState& s, const MotorLimits& limits, double dt_s);
  void input_euler_angle_roll_pitch_yaw_plain(double roll_rad, double pitch_rad, double yaw_rad, bool slew_yaw,
                                              double dt_s);

  double target_roll_rad() const { return target_euler_.x(); }
  double target_pitch_rad() const { return target_euler_.y(); }
  double target_yaw_rad() const { return target_euler_.z(); }
  const AttitudeParams& params() const { return params_; }
  AttitudeParams& mutable_params() { return params_; }

  /// Throttle with ArduPilot's angle boost (1/cos tilt, cut when close to inverted).
  static double boosted_throttle(double throttle, const QuadState& s);

 private:
  // the two functions' arithmetic, defined inline in the .cpp into each copy: for the build's baseline and for AVX
  void input_euler_angle_roll_pitch_yaw_body(double roll_rad, double pitch_rad, double yaw_rad, bool slew_yaw,
                                             double dt_s);
  RateOutputs update_body(const QuadState& s, const MotorLimits& limits, double dt_s);
#if defined(SKYWEAVE_AVX_COPY)
  void input_euler_angle_roll_pitch_yaw_avx(double roll_rad, double pitch_rad, double yaw_rad, bool slew_yaw,
                                            double dt_s);
  RateOutputs update_avx(const QuadState& s, const MotorLimits& limits, double dt_s);
#endif
  void shape_roll_pitch(double roll_rad, double pitch_rad, double p_inv_s, double dt_s);
  void shape_yaw(double desired_yaw_rad, double p_inv_s, double dt_s);
  double input_p() const;  // sqrt controller gain 1 / ATC_INPUT_TC

  AttitudeParams params_;
  PidPair rate_roll_pitch_;  // ATC_RAT_RLL_*, ATC_RAT_PIT_*: same dt, limit flag and resets
  Pid rate_yaw_;
  Vec3 target_euler_ = Vec3::Zero();       // roll, pitch, yaw target
  Vec3 target_euler_rate_ = Vec3::Zero();  // shaped Euler rates (feed-forward)
  lanes::HalfAngleSinCosPair half_roll_pitch_;  // of target_euler_, for update()
  HalfAngleSinCos half_yaw_;
  // reset_to's last attitude and its Euler angles
  Eigen::Quaterniond reset_from_{NAN, NAN, NAN, NAN};
  Vec3 reset_euler_ = Vec3::Zero();
};

}  // namespace skyweave::autopilot
