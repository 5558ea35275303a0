#include <algorithm>
#include <cmath>

#include "modes/modes.hpp"

namespace skyweave::autopilot {

bool ModeGuided::init(bool /*ignore_checks*/, std::string& /*reason*/) {
  ControlStack& s = stack();
  set_wpnav_limits();
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  // ArduCopter starts GUIDED in velocity control with a zero target: the vehicle stops and holds
  submode_ = SubMode::VelAccel;
  target_vel_ned_m_s_ = Vec3::Zero();
  last_target_time_ = v_.now();
  use_yaw_ = false;
  use_yaw_rate_ = false;
  yaw_target_rad_ = s.attitude.target_yaw_rad();
  takeoff_.stop();
  arrived_ = false;
  arrival_pending_ = false;
  paused_ = false;
  return true;
}

bool ModeGuided::do_user_takeoff_start(double alt_m) {
  submode_ = SubMode::TakeOff;
  takeoff_.start(v_, alt_m);
  use_yaw_ = false;
  use_yaw_rate_ = false;
  yaw_target_rad_ = v_.yaw_rad();
  v_.set_auto_armed(true);
  return true;
}

bool ModeGuided::set_destination(const Vec2& ne_m, double alt_above_home_m, bool use_yaw, double yaw_rad) {
  // once airborne a position target ends the takeoff climb at once (as in ArduCopter); before lift-off it would
  // put the vehicle back into ground handling, so it is refused until the vehicle has left the ground
  if (taking_off_on_ground()) return false;
  submode_ = SubMode::Pos;
  target_ned_m_ = Vec3(ne_m.x(), ne_m.y(), v_.home().ned_m.z() - alt_above_home_m);
  use_yaw_ = use_yaw;
  use_yaw_rate_ = false;
  if (use_yaw) yaw_target_rad_ = yaw_rad;
  arrived_ = false;
  last_target_time_ = v_.now();
  return true;
}

void ModeGuided::set_velocity(const Vec3& vel_ned_m_s, bool use_yaw, double yaw_rad, bool use_yaw_rate,
                              double yaw_rate_rad_s) {
  if (taking_off_on_ground()) return;
  submode_ = SubMode::VelAccel;
  target_vel_ned_m_s_ = vel_ned_m_s;
  use_yaw_ = use_yaw;
  use_yaw_rate_ = use_yaw_rate;
  if (use_yaw) yaw_target_rad_ = yaw_rad;
  yaw_rate_rad_s_ = yaw_rate_rad_s;
  last_target_time_ = v_.now();
}

void ModeGuided::set_destination_posvel(const Vec3& pos_ned_m, const Vec3& vel_ned_m_s, bool use_yaw, double yaw_rad) {
  if (taking_off_on_ground()) return;
  submode_ = SubMode::PosVelAccel;
  target_ned_m_ = pos_ned_m;
  target_vel_ned_m_s_ = vel_ned_m_s;
  use_yaw_ = use_yaw;
  use_yaw_rate_ = false;
  if (use_yaw) yaw_target_rad_ = yaw_rad;
  last_target_time_ = v_.now();
}

void ModeGuided::stop() { set_velocity(Vec3::Zero(), false, 0.0, false, 0.0); }

bool ModeGuided::pause() {
  if (taking_off_on_ground()) return false;
  if (paused_) return true;
  paused_ = true;
  paused_submode_ = submode_;
  paused_target_ned_m_ = target_ned_m_;
  const bool keep_yaw = use_yaw_;
  stop();
  use_yaw_ = keep_yaw;
  return true;
}

bool ModeGuided::resume() {
  if (!paused_) return false;
  paused_ = false;
  if (paused_submode_ == SubMode::Pos) {
    submode_ = SubMode::Pos;
    target_ned_m_ = paused_target_ned_m_;
    arrived_ = false;
  }
  return true;
}

bool ModeGuided::take_arrival() {
  const bool a = arrival_pending_;
  arrival_pending_ = false;
  return a;
}

double ModeGuided::auto_yaw(bool moving) {
  // WP_YAW_BEHAVIOR 2/1: face the direction of travel while moving; otherwise hold the last heading
  const int behavior = v_.params().get_int(ParamId::WP_YAW_BEHAVIOR);
  if (use_yaw_) return yaw_target_rad_;
  if (moving && behavior != 0) {
    const Vec2& vd = stack().position.vel_desired_xy();
    if (vd.norm() > 0.05 * stack().position.max_speed_xy()) yaw_target_rad_ = std::atan2(vd.y(), vd.x());
  }
  return yaw_target_rad_;
}

void ModeGuided::run() {
  switch (submode_) {
    case SubMode::TakeOff: takeoff_run(); break;
    case SubMode::Pos: pos_run(); break;
    case SubMode::VelAccel: vel_run(); break;
    case SubMode::PosVelAccel: posvel_run(); break;
  }
}

void ModeGuided::takeoff_run() {
  if (!v_.armed() || !v_.auto_armed()) {
    make_safe_ground_handling();
    return;
  }
  takeoff_.run(v_, yaw_target_rad_);
  if (takeoff_.complete()) {
    // continue as a position hold at the takeoff target, keeping the shaped state
    const Vec2 ne = stack().position.pos_target_xy();
    submode_ = SubMode::Pos;
    target_ned_m_ = Vec3(ne.x(), ne.y(), v_.home().ned_m.z() - takeoff_.target_alt_m());
    arrived_ = false;
  }
}

void ModeGuided::pos_run() {
  ControlStack& s = stack();
  if (!v_.armed() || !v_.auto_armed() || v_.land_complete()) {
    make_safe_ground_handling();
    return;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  keep_wpnav_limits();
  s.position.input_pos_xy(target_ned_m_.head<2>(), v_.dt());
  s.position.input_pos_vel_z(-target_ned_m_.z(), 0.0, v_.dt());
  run_position_controllers(auto_yaw(true), true);
  // arrival: the shaped target has come to rest on the destination (checked only until it has)
  if (arrived_) return;
  const double dist = (Vec2(s.position.pos_target_xy() - target_ned_m_.head<2>())).norm() +
                      std::fabs(s.position.pos_target_z() + target_ned_m_.z());
  if (dist < 0.01 && s.position.vel_desired_xy().norm() < 0.05) {
    arrived_ = true;
    arrival_pending_ = true;
  }
}

void ModeGuided::vel_run() {
  ControlStack& s = stack();
  if (!v_.armed() || !v_.auto_armed() || v_.land_complete()) {
    make_safe_ground_handling();
    return;
  }
  // velocity targets time out after GUID_TIMEOUT: stop
  if (v_.now() - last_target_time_ > Duration::from_seconds(v_.tun().guid_timeout_s)) {
    target_vel_ned_m_s_ = Vec3::Zero();
    use_yaw_rate_ = false;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  keep_wpnav_limits();
  s.position.input_vel_accel_xy(target_vel_ned_m_s_.head<2>(), Vec2::Zero(), v_.dt());
  s.position.input_vel_z(-target_vel_ned_m_s_.z(), v_.dt());
  if (use_yaw_rate_) {
    const Vec2 rp = s.position.update_xy(s.state(), v_.heading(), v_.dt());
    s.throttle = s.position.update_z(s.state(), s.motors.limits(), v_.tun().hover_throttle, v_.dt());
    s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(rp.x(), rp.y(), yaw_rate_rad_s_, v_.dt());
    yaw_target_rad_ = s.attitude.target_yaw_rad();
  } else {
    run_position_controllers(auto_yaw(true), true);
  }
}

void ModeGuided::posvel_run() {
  ControlStack& s = stack();
  if (!v_.armed() || !v_.auto_armed() || v_.land_complete()) {
    make_safe_ground_handling();
    return;
  }
  if (v_.now() - last_target_time_ > Duration::from_seconds(v_.tun().guid_timeout_s)) {
    target_vel_ned_m_s_ = Vec3::Zero();
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  keep_wpnav_limits();
  // the target moves with its velocity
  target_ned_m_ += target_vel_ned_m_s_ * v_.dt();
  s.position.input_pos_xy(target_ned_m_.head<2>(), v_.dt(), target_vel_ned_m_s_.head<2>());
  s.position.input_pos_vel_z(-target_ned_m_.z(), -target_vel_ned_m_s_.z(), v_.dt());
  run_position_controllers(auto_yaw(true), true);
}

}  // namespace skyweave::autopilot
