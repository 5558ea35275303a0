#include "control/position_controller.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace skyweave::autopilot {
namespace {

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// tan and cos of a lean angle, with the exact values for a level start: the ground hand-overs (disarmed, spooling,
// throttle slew before lift-off) call init_xy with zero leans every loop. tan(+-0) = +-0 and cos(+-0) = 1 exactly,
// so the results are the libm ones bit for bit (issue 12).
double tan_of_lean(double rad) { return rad == 0.0 ? rad : std::tan(rad); }
double cos_of_lean(double rad) { return rad == 0.0 ? 1.0 : std::cos(rad); }

// how close a settling shaped target must come to rest on its destination to be put there (see input_pos_xy)
constexpr double kSettledPos_m = 1e-6;
constexpr double kSettledVel_m_s = 1e-6;
constexpr double kSettledAccel_m_s2 = 1e-6;

bool within(double v, double target, double tol) { return std::fabs(v - target) <= tol; }

}  // namespace

bool PositionController::xy_at_rest() const {
  return vel_desired_xy_.x() == 0.0 && vel_desired_xy_.y() == 0.0 && accel_desired_xy_.x() == 0.0 &&
         accel_desired_xy_.y() == 0.0;
}

bool PositionController::xy_settled() const {
  return within(vel_desired_xy_.x(), 0.0, kSettledVel_m_s) && within(vel_desired_xy_.y(), 0.0, kSettledVel_m_s) &&
         within(accel_desired_xy_.x(), 0.0, kSettledAccel_m_s2) &&
         within(accel_desired_xy_.y(), 0.0, kSettledAccel_m_s2);
}

void PositionController::rest_xy() {
  vel_desired_xy_ = Vec2::Zero();
  accel_desired_xy_ = Vec2::Zero();
}

bool PositionController::z_at_rest_on(double alt_m) const {
  return vel_desired_z_ == 0.0 && accel_desired_z_ == 0.0 && alt_desired_ == alt_m;
}

bool PositionController::z_settled_on(double alt_m) const {
  return within(vel_desired_z_, 0.0, kSettledVel_m_s) && within(accel_desired_z_, 0.0, kSettledAccel_m_s2) &&
         within(alt_desired_, alt_m, kSettledPos_m);
}

void PositionController::rest_z_on(double alt_m) {
  alt_desired_ = alt_m;
  vel_desired_z_ = 0.0;
  accel_desired_z_ = 0.0;
}

PositionController::PositionController(const PositionParams& params)
    : params_(params), vel_xy_(params.vel_xy, params.vel_xy), vel_z_(params.vel_z), accel_z_pid_(params.accel_z) {}

void PositionController::init_xy(const QuadState& s, double lean_roll_rad, double lean_pitch_rad) {
  pos_desired_xy_ = s.position_ned_m.head<2>();
  vel_desired_xy_ = s.velocity_ned_m_s.head<2>();
  // acceleration implied by the current lean, so the hand-over does not jerk the vehicle
  const double g = 9.80665;
  const Heading h = Heading::from_attitude(s.attitude);
  const double fwd = -g * tan_of_lean(lean_pitch_rad);
  const double right = g * tan_of_lean(lean_roll_rad) / std::max(cos_of_lean(lean_pitch_rad), 0.1);
  accel_desired_xy_ = Vec2(fwd * h.cos_yaw - right * h.sin_yaw, fwd * h.sin_yaw + right * h.cos_yaw);
  const double accel_len = accel_desired_xy_.norm();
  if (accel_len > accel_xy_) accel_desired_xy_ *= accel_xy_ / accel_len;
  vel_xy_.reset();
  xy_active_ = true;
}

void PositionController::init_z(const QuadState& s, double throttle, double hover_throttle) {
  alt_desired_ = -s.position_ned_m.z();
  vel_desired_z_ = -s.velocity_ned_m_s.z();
  accel_desired_z_ = clamp(-s.accel_ned_m_s2.z(), -accel_z_, accel_z_);
  accel_target_z_ = accel_desired_z_;
  vel_z_.reset();
  accel_z_pid_.reset();
  accel_z_pid_.set_integrator(throttle - hover_throttle);
}

// A shaped target at rest (zero velocity and acceleration) on a still destination is a fixed point of the
// shaping: the integration adds zero and every shaping stage asks for zero, so the input calls below return at
// once there. A settling target only creeps towards that point (the jerk-limited approach is asymptotic), so once
// it is within kSettled* of it (a micrometre, a micrometre per second, per second squared: far below anything the
// vehicle or its sensors can show) it is put there exactly. A holding vehicle (GUIDED at its destination, the
// takeoff's horizontal hold, the loiter of a mission) then skips its shaping every loop (issue 12).
void PositionController::input_pos_xy(const Vec2& pos_ne_m, double dt_s, const Vec2& vel_ne_m_s) {
  const bool still = vel_ne_m_s.x() == 0.0 && vel_ne_m_s.y() == 0.0;
  if (still && xy_at_rest() && pos_desired_xy_ == pos_ne_m) return;
  update_pos_vel_accel(pos_desired_xy_, vel_desired_xy_, accel_desired_xy_, dt_s);
  shape_pos_vel_accel(pos_ne_m, vel_ne_m_s, Vec2::Zero(), pos_desired_xy_, vel_desired_xy_, accel_desired_xy_,
                      speed_xy_, accel_xy_, params_.jerk_xy_m_s3, dt_s, false);
  if (still && xy_settled() && within(pos_desired_xy_.x(), pos_ne_m.x(), kSettledPos_m) &&
      within(pos_desired_xy_.y(), pos_ne_m.y(), kSettledPos_m)) {
    pos_desired_xy_ = pos_ne_m;
    rest_xy();
  }
}

void PositionController::input_vel_accel_xy(const Vec2& vel_ne_m_s, const Vec2& accel_ne_m_s2, double dt_s) {
  const bool still = vel_ne_m_s.x() == 0.0 && vel_ne_m_s.y() == 0.0 && accel_ne_m_s2.x() == 0.0 &&
                     accel_ne_m_s2.y() == 0.0;
  if (still && xy_at_rest()) return;
  update_pos_vel_accel(pos_desired_xy_, vel_desired_xy_, accel_desired_xy_, dt_s);
  Vec2 vel = vel_ne_m_s;
  const double speed = vel.norm();
  if (speed > speed_xy_) vel *= speed_xy_ / speed;
  shape_vel_accel(vel, accel_ne_m_s2, vel_desired_xy_, accel_desired_xy_, accel_xy_, params_.jerk_xy_m_s3, dt_s, false);
  if (still && xy_settled()) rest_xy();
}

[[gnu::always_inline]] inline void PositionController::input_pos_vel_z_body(double alt_m, double vel_up_m_s,
                                                                             double dt_s) {
  const bool still = vel_up_m_s == 0.0;
  if (still && z_at_rest_on(alt_m)) return;
  update_pos_vel_accel(alt_desired_, vel_desired_z_, accel_desired_z_, dt_s);
  shape_pos_vel_accel(alt_m, vel_up_m_s, 0.0, alt_desired_, vel_desired_z_, accel_desired_z_, -speed_down_, speed_up_,
                      -accel_z_, accel_z_, params_.jerk_z_m_s3, dt_s, false);
  if (still && z_settled_on(alt_m)) rest_z_on(alt_m);
}

void PositionController::input_vel_z(double vel_up_m_s, double dt_s) {
  update_pos_vel_accel(alt_desired_, vel_desired_z_, accel_desired_z_, dt_s);
  shape_vel_accel(clamp(vel_up_m_s, -speed_down_, speed_up_), 0.0, vel_desired_z_, accel_desired_z_, -accel_z_,
                  accel_z_, params_.jerk_z_m_s3, dt_s, false);
}

void PositionController::set_pos_target_z_from_climb_rate(double vel_up_m_s, double dt_s) {
  input_vel_z(vel_up_m_s, dt_s);
}

void PositionController::relax_z_target(const QuadState& s) {
  alt_desired_ = -s.position_ned_m.z();
  vel_desired_z_ = 0.0;
  accel_desired_z_ = 0.0;
}

[[gnu::always_inline]] inline Vec2 PositionController::update_xy_body(const QuadState& s, const Heading& heading,
                                                                       double dt_s) {
  const Vec2 pos = s.position_ned_m.head<2>();
  const Vec2 vel = s.velocity_ned_m_s.head<2>();
  const Vec2 vel_target = sqrt_controller(Vec2(pos_desired_xy_ - pos), params_.pos_xy_p, accel_xy_, dt_s) + vel_desired_xy_;
  const double g = 9.80665;
  const double accel_limit = lean_accel_limit();
  // the integrator stops growing while the lean limit was active in the previous step
  const std::array<double, 2> pid =
      vel_xy_.update(vel_target.x(), vel_target.y(), vel.x(), vel.y(), dt_s, xy_accel_limited_);
  Vec2 accel(pid[0], pid[1]);
  accel += accel_desired_xy_;
  xy_accel_limited_ = accel.norm() > accel_limit;
  if (xy_accel_limited_) accel *= accel_limit / accel.norm();
  // acceleration NE -> lean angles for the heading
  const double cy = heading.cos_yaw, sy = heading.sin_yaw;
  const double fwd = accel.x() * cy + accel.y() * sy;
  const double right = -accel.x() * sy + accel.y() * cy;
  const double tan_pitch = -fwd / g;
  // cos(atan(t)) = 1 / sqrt(1 + t^2): one sqrt instead of a cosine
  const double tan_roll = right / (g * std::sqrt(1.0 + tan_pitch * tan_pitch));
  const std::array<double, 2> roll_pitch = lean_atan_pair(tan_roll, tan_pitch);
  return {roll_pitch[0], roll_pitch[1]};
}

[[gnu::always_inline]] inline double PositionController::update_z_body(const QuadState& s, const MotorLimits& limits,
                                                                        double hover_throttle, double dt_s) {
  const double alt = -s.position_ned_m.z();
  const double climb = -s.velocity_ned_m_s.z();
  const double vel_target = sqrt_controller(alt_desired_ - alt, params_.pos_z_p, accel_z_, dt_s) + vel_desired_z_;
  accel_target_z_ = vel_z_.update(vel_target, climb, dt_s) + accel_desired_z_;
  const double accel_up = -s.accel_ned_m_s2.z();
  const double err = accel_target_z_ - accel_up;
  const bool limit = (limits.throttle_lower && err < 0.0) || (limits.throttle_upper && err > 0.0);
  return hover_throttle + accel_z_pid_.update(accel_target_z_, accel_up, dt_s, limit);
}

// The copies of the three bodies (cpu_copy.hpp; the header picks one): out of line, each with its inline helpers
[[gnu::noinline]] void PositionController::input_pos_vel_z_plain(double alt_m, double vel_up_m_s, double dt_s) {
  input_pos_vel_z_body(alt_m, vel_up_m_s, dt_s);
}
[[gnu::noinline]] Vec2 PositionController::update_xy_plain(const QuadState& s, const Heading& heading, double dt_s) {
  return update_xy_body(s, heading, dt_s);
}
[[gnu::noinline]] double PositionController::update_z_plain(const QuadState& s, const MotorLimits& limits,
                                                            double hover_throttle, double dt_s) {
  return update_z_body(s, limits, hover_throttle, dt_s);
}
#if defined(SKYWEAVE_AVX_COPY)
[[SKYWEAVE_AVX_COPY_ATTRIBUTES]] void PositionController::input_pos_vel_z_avx(double alt_m, double vel_up_m_s,
                                                                              double dt_s) {
  input_pos_vel_z_body(alt_m, vel_up_m_s, dt_s);
}
[[SKYWEAVE_AVX_COPY_ATTRIBUTES]] Vec2 PositionController::update_xy_avx(const QuadState& s, const Heading& heading,
                                                                        double dt_s) {
  return update_xy_body(s, heading, dt_s);
}
[[SKYWEAVE_AVX_COPY_ATTRIBUTES]] double PositionController::update_z_avx(const QuadState& s, const MotorLimits& limits,
                                                                         double hover_throttle, double dt_s) {
  return update_z_body(s, limits, hover_throttle, dt_s);
}
#endif

Vec2 PositionController::stopping_point_xy(const QuadState& s) const {
  const Vec2 pos = s.position_ned_m.head<2>();
  const Vec2 vel = s.velocity_ned_m_s.head<2>();
  const double speed = vel.norm();
  if (speed <= 1e-6) return pos;
  const double dist = inv_sqrt_controller(speed, params_.pos_xy_p, accel_xy_);
  return pos + vel * (dist / speed);
}

double PositionController::stopping_point_z(const QuadState& s) const {
  const double alt = -s.position_ned_m.z();
  const double climb = -s.velocity_ned_m_s.z();
  return alt + inv_sqrt_controller(climb, params_.pos_z_p, accel_z_);
}

}  // namespace skyweave::autopilot
