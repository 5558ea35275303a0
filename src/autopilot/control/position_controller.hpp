#pragma once
// Position control after ArduPilot AC_PosControl. A kinematic target (position, velocity, acceleration) is shaped
// with jerk and acceleration limits; the vehicle tracks it with position P (sqrt controller) -> velocity PID ->
// acceleration, which becomes lean angles (horizontal) or throttle around the hover throttle (vertical).
// Horizontal axes are NE metres; vertical is altitude UP in metres (alt = -z_ned). Pure: dt is passed in.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "control/motors.hpp"
#include "control/pid.hpp"
#include "control/shaping.hpp"
#include "cpu_copy.hpp"
#include "dynamics/quad_dynamics.hpp"

namespace skyweave::autopilot {

struct PositionParams {
  double pos_xy_p = 1.0;                                   // PSC_POSXY_P
  PidGains vel_xy{2.0, 1.0, 0.5, 0.0, 10.0, 5.0, 5.0};     // PSC_VELXY_P/I/D, IMAX 1000 cm/s^2, FLTE/FLTD 5 Hz
  double pos_z_p = 1.0;                                    // PSC_POSZ_P
  PidGains vel_z{5.0, 0.0, 0.0, 0.0, 10.0, 5.0, 0.0};      // PSC_VELZ_P, FLTE 5 Hz
  // PSC_ACCZ_P 0.5, I 1.0, IMAX 800 in ArduPilot's throttle-per-mille per cm/s^2, here throttle per m/s^2
  PidGains accel_z{0.05, 0.1, 0.0, 0.0, 0.8, 20.0, 0.0};
  double jerk_xy_m_s3 = 5.0;                               // PSC_JERK_XY
  double jerk_z_m_s3 = 5.0;                                // PSC_JERK_Z
  double angle_max_rad = 30.0 * 3.14159265358979323846 / 180.0;
};

/// Cosine and sine of the heading: what update_xy needs from the yaw. From the attitude they are two ratios of
/// quaternion terms (yaw = atan2(2(wz + xy), 1 - 2(y^2 + z^2)), ZYX), so a step needs no sincos of an atan2.
struct Heading {
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
  static Heading from_yaw(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
  // inline: the vehicle works it out after every loop (issue 12)
  static Heading from_attitude(const Eigen::Quaterniond& q) {
    const double n = 2.0 * (q.w() * q.z() + q.x() * q.y());
    const double d = 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z());
    const double h = std::sqrt(n * n + d * d);
    if (!(h > 0.0)) return {};  // straight up or down: atan2(0, 0) = 0
    return {d / h, n / h};
  }
};

/// Largest |tan| lean_atan sums from the series (about 7.1 degrees of lean: hover and gentle moves).
inline constexpr double kLeanAtanSeriesMax = 0.125;

/// atan of a lean angle's tangent. For |t| <= kLeanAtanSeriesMax it is the Taylor series t - t^3/3 + ... + t^17/17
/// (Horner in t^2): the first term left off is below 0.125^18 / 19 ~ 3e-18 of the result, under a thirtieth of an ulp,
/// so the result is within an ulp or two of libm, with the same bits on every machine (the components build with
/// -ffp-contract=off; glibc picks an FMA or a non-FMA atan by CPU) for half the instructions of the libm call: the
/// lean angles of a vehicle holding position are two atan every loop (issue 12). ArduPilot's accel_to_lean_angles
/// (AC_PosControl.cpp) works them out with single-precision atanf. Beyond the range: libm.
inline double lean_atan(double t) {
  if (!(std::fabs(t) <= kLeanAtanSeriesMax)) return std::atan(t);
  const double z = t * t;
  return t * (1.0 + z * (-1.0 / 3.0 + z * (1.0 / 5.0 + z * (-1.0 / 7.0 + z * (1.0 / 9.0 + z * (-1.0 / 11.0 +
         z * (1.0 / 13.0 + z * (-1.0 / 15.0 + z * (1.0 / 17.0)))))))));
}

/// lean_atan of two tangents, {lean_atan(a), lean_atan(b)} bit for bit: when both are in the series range the two
/// Horner sums run in the two lanes of SSE2 registers (GCC vector extensions), each lane doing the scalar series'
/// operations in the same order, so half the series instructions (update_xy's roll and pitch; issue 12).
/// position_controller_test checks the identity with the scalar form.
inline std::array<double, 2> lean_atan_pair(double a, double b) {
  if (!(std::fabs(a) <= kLeanAtanSeriesMax && std::fabs(b) <= kLeanAtanSeriesMax)) return {lean_atan(a), lean_atan(b)};
  using V2 = double __attribute__((vector_size(16)));
  const V2 t{a, b};
  const V2 z = t * t;
  const V2 r = t * (1.0 + z * (-1.0 / 3.0 + z * (1.0 / 5.0 + z * (-1.0 / 7.0 + z * (1.0 / 9.0 + z * (-1.0 / 11.0 +
               z * (1.0 / 13.0 + z * (-1.0 / 15.0 + z * (1.0 / 17.0)))))))));
  return {r[0], r[1]};
}

class PositionController {
 public:
  explicit PositionController(const PositionParams& params = {});

  // limits (SI): horizontal speed and acceleration; vertical speeds down/up (positive numbers) and acceleration.
  // inline: the position modes set them every loop (ArduCopter's set_max_speed_accel_xy/z calls; issue 12)
  void set_max_speed_accel_xy(double speed_m_s, double accel_m_s2) {
    ++limits_generation_;
    speed_xy_ = std::max(speed_m_s, 0.1);
    // never shape more acceleration than the lean limit can give
    accel_xy_ = std::clamp(accel_m_s2, 0.1, lean_accel_limit());
  }
  void set_max_speed_accel_z(double speed_down_m_s, double speed_up_m_s, double accel_m_s2) {
    ++limits_generation_;
    speed_down_ = std::max(std::fabs(speed_down_m_s), 0.05);
    speed_up_ = std::max(std::fabs(speed_up_m_s), 0.05);
    accel_z_ = std::max(accel_m_s2, 0.1);
  }
  double max_speed_xy() const { return speed_xy_; }
  double max_accel_xy() const { return accel_xy_; }
  double max_speed_up() const { return speed_up_; }
  double max_speed_down() const { return speed_down_; }
  double max_accel_z() const { return accel_z_; }
  /// Moves on every set_max_speed_accel_xy/z call: a caller that set the limits can tell that nobody has set them
  /// since (Mode::keep_wpnav_limits).
  uint32_t limits_generation() const { return limits_generation_; }

  /// Starts horizontal control from the current state (target = position, velocity, acceleration now).
  void init_xy(const QuadState& s, double lean_roll_rad, double lean_pitch_rad);
  /// Starts vertical control from the current state; the integrator takes over `throttle` - hover.
  void init_z(const QuadState& s, double throttle, double hover_throttle);
  bool xy_active() const { return xy_active_; }

  /// Shapes the kinematic target towards a NE position (metres from the start point), optionally moving at
  /// `vel_ne_m_s` (the caller then advances the position itself). The input calls put a target that has settled
  /// within a micrometre (per second, per second squared) of rest on a still destination exactly at rest there,
  /// and skip the shaping while it stays so (the .cpp says why).
  void input_pos_xy(const Vec2& pos_ne_m, double dt_s, const Vec2& vel_ne_m_s = Vec2::Zero());
  /// Shapes towards a velocity (and feed-forward acceleration); the position target follows.
  void input_vel_accel_xy(const Vec2& vel_ne_m_s, const Vec2& accel_ne_m_s2, double dt_s);
  /// Shapes towards an altitude above home (metres, up) with an optional velocity feed-forward.
  // (from a copy compiled for AVX on CPUs that have it, as update_xy() and update_z() below)
  void input_pos_vel_z(double alt_m, double vel_up_m_s, double dt_s) {
    SKYWEAVE_CALL_CPU_COPY(input_pos_vel_z_avx, input_pos_vel_z_plain, alt_m, vel_up_m_s, dt_s);
  }
  /// input_pos_vel_z() in the build's baseline instructions: the reference its AVX copy must match bit for bit.
  void input_pos_vel_z_plain(double alt_m, double vel_up_m_s, double dt_s);
  /// Shapes towards a climb rate (m/s, up).
  void input_vel_z(double vel_up_m_s, double dt_s);
  /// Moves the altitude target by climb_rate*dt without shaping (used when landing into the ground).
  void set_pos_target_z_from_climb_rate(double vel_up_m_s, double dt_s);
  /// Keeps the target where it is (used for "stop" and after completing a move).
  void relax_z_target(const QuadState& s);

  /// Tracks the horizontal target; returns (roll, pitch) lean targets in radians for heading `yaw_rad`.
  Vec2 update_xy(const QuadState& s, double yaw_rad, double dt_s) { return update_xy(s, Heading::from_yaw(yaw_rad), dt_s); }
  // The two trackers run from a copy compiled for AVX on CPUs that have it (cpu_copy.hpp: the same source and bits,
  // fewer instructions), picked here so that the caller calls it directly.
  Vec2 update_xy(const QuadState& s, const Heading& heading, double dt_s) {
    SKYWEAVE_CALL_CPU_COPY(update_xy_avx, update_xy_plain, s, heading, dt_s);
  }
  /// Tracks the vertical target; returns throttle (thrust fraction, before angle boost).
  double update_z(const QuadState& s, const MotorLimits& limits, double hover_throttle, double dt_s) {
    SKYWEAVE_CALL_CPU_COPY(update_z_avx, update_z_plain, s, limits, hover_throttle, dt_s);
  }
  /// update_xy() and update_z() in the build's baseline instructions (SSE2 on x86-64): the reference their AVX copies
  /// must match bit for bit (position_controller_test.cpp).
  Vec2 update_xy_plain(const QuadState& s, const Heading& heading, double dt_s);
  double update_z_plain(const QuadState& s, const MotorLimits& limits, double hover_throttle, double dt_s);

  const Vec2& pos_target_xy() const { return pos_desired_xy_; }
  const Vec2& vel_desired_xy() const { return vel_desired_xy_; }
  double pos_target_z() const { return alt_desired_; }
  double vel_desired_z() const { return vel_desired_z_; }
  double accel_target_z() const { return accel_target_z_; }
  /// Stopping point from the current target motion (for BRAKE/LOITER entry and mode changes).
  Vec2 stopping_point_xy(const QuadState& s) const;
  double stopping_point_z(const QuadState& s) const;
  PositionParams& mutable_params() { return params_; }
  /// Copies the PID gains from mutable_params() into the controllers (integrators are kept).
  void apply_gains() {
    vel_xy_.set_gains(params_.vel_xy, params_.vel_xy);
    vel_z_.gains() = params_.vel_z;
    accel_z_pid_.gains() = params_.accel_z;
  }

 private:
  PositionParams params_;
  // the north and east velocity loops: one PidPair, lane 0 north, lane 1 east (same gains, dt and saturation flag;
  // each lane computes what a Pid does, bit for bit)
  PidPair vel_xy_;
  Pid vel_z_, accel_z_pid_;
  double speed_xy_ = 10.0, accel_xy_ = 2.5;
  double speed_up_ = 2.5, speed_down_ = 1.5, accel_z_ = 1.0;
  uint32_t limits_generation_ = 0;
  bool xy_active_ = false;
  bool xy_accel_limited_ = false;
  double tan_angle_for_ = -1.0, accel_lean_limit_ = 0.0;  // g tan(angle_max), cached
  double lean_accel_limit() {
    if (params_.angle_max_rad != tan_angle_for_) {
      tan_angle_for_ = params_.angle_max_rad;
      accel_lean_limit_ = 9.80665 * std::tan(params_.angle_max_rad);
    }
    return accel_lean_limit_;
  }
  // input_pos_vel_z()'s, update_xy()'s and update_z()'s arithmetic, defined inline in the .cpp into each copy: for
  // the build's baseline and for AVX
  void input_pos_vel_z_body(double alt_m, double vel_up_m_s, double dt_s);
  Vec2 update_xy_body(const QuadState& s, const Heading& heading, double dt_s);
  double update_z_body(const QuadState& s, const MotorLimits& limits, double hover_throttle, double dt_s);
#if defined(SKYWEAVE_AVX_COPY)
  void input_pos_vel_z_avx(double alt_m, double vel_up_m_s, double dt_s);
  Vec2 update_xy_avx(const QuadState& s, const Heading& heading, double dt_s);
  double update_z_avx(const QuadState& s, const MotorLimits& limits, double hover_throttle, double dt_s);
#endif
  // the horizontal shaped target: exactly at rest; within the settling tolerances of rest; put at rest
  bool xy_at_rest() const;
  bool xy_settled() const;
  void rest_xy();
  // the vertical shaped target, the same three states on a destination altitude
  bool z_at_rest_on(double alt_m) const;
  bool z_settled_on(double alt_m) const;
  void rest_z_on(double alt_m);
  // shaped kinematic targets
  Vec2 pos_desired_xy_ = Vec2::Zero(), vel_desired_xy_ = Vec2::Zero(), accel_desired_xy_ = Vec2::Zero();
  double alt_desired_ = 0.0, vel_desired_z_ = 0.0, accel_desired_z_ = 0.0;
  double accel_target_z_ = 0.0;
};

}  // namespace skyweave::autopilot
