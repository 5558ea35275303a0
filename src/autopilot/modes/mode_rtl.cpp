// RTL after ArduCopter mode_rtl.cpp: initial climb (RTL_ALT or current + RTL_CLIMB_MIN, limited near home by
// RTL_CONE_SLOPE, never below the current altitude), return at RTL_SPEED (0 = WPNAV_SPEED), loiter
// RTL_LOIT_TIME over home, then land and disarm (or hold at RTL_ALT_FINAL when it is set).
#include <algorithm>
#include <cmath>

#include "modes/modes.hpp"

namespace skyweave::autopilot {

void ModeRtl::set_rtl_limits() {
  const Tunables& t = v_.tun();
  set_wpnav_limits();
  if (t.rtl_speed_m_s > 0.0) stack().position.set_max_speed_accel_xy(t.rtl_speed_m_s, t.wp_accel_m_s2);
}

bool ModeRtl::init(bool /*ignore_checks*/, std::string& reason) {
  if (!v_.home().set) {
    reason = "requires position";
    return false;
  }
  ControlStack& s = stack();
  const Tunables& t = v_.tun();
  set_rtl_limits();
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, t.hover_throttle);
  const double cur = v_.alt_above_home_m();
  const double dist = (s.state().position_ned_m.head<2>() - v_.home().ned_m.head<2>()).norm();
  double target = std::max(t.rtl_alt_m, cur + t.rtl_climb_min_m);
  if (t.rtl_cone_slope > 0.5) target = std::max(cur, std::min(target, std::max(dist * t.rtl_cone_slope, cur + 2.5)));
  return_alt_m_ = std::max(target, cur);
  climb_ne_m_ = s.position.stopping_point_xy(s.state());
  yaw_hold_rad_ = s.attitude.target_yaw_rad();
  state_ = v_.land_complete() ? State::Land : State::Climb;
  return true;
}

bool ModeRtl::target_reached(const Vec2& ne, double up_m) const {
  const PositionController& p = v_.stack().position;
  const bool target_arrived = (p.pos_target_xy() - ne).norm() < 0.01 && std::fabs(p.pos_target_z() - up_m) < 0.01 &&
                              p.vel_desired_xy().norm() < 0.05 && std::fabs(p.vel_desired_z()) < 0.05;
  const Vec3 here = v_.state().position_ned_m;
  const bool close = (here.head<2>() - ne).norm() < v_.tun().wp_radius_m && std::fabs(-here.z() - up_m) < 0.5;
  return target_arrived && close;
}

void ModeRtl::run() {
  ControlStack& s = stack();
  if (state_ == State::Land) {
    land_run(true);
    return;
  }
  if (!v_.armed() || !v_.auto_armed() || v_.land_complete()) {
    make_safe_ground_handling();
    if (v_.armed() && v_.land_complete()) state_ = State::Land;
    return;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  set_rtl_limits();
  const Vec2 home = v_.home().ned_m.head<2>();
  const double up = return_alt_m_ - v_.home().ned_m.z();  // relative to the start point
  switch (state_) {
    case State::Climb:
      s.position.input_pos_xy(climb_ne_m_, v_.dt());
      s.position.input_pos_vel_z(up, 0.0, v_.dt());
      if (target_reached(climb_ne_m_, up)) state_ = State::Return;
      break;
    case State::Return:
      s.position.input_pos_xy(home, v_.dt());
      s.position.input_pos_vel_z(up, 0.0, v_.dt());
      if (target_reached(home, up)) {
        state_ = State::Loiter;
        loiter_start_ = v_.now();
      }
      break;
    case State::Loiter:
      s.position.input_pos_xy(home, v_.dt());
      s.position.input_pos_vel_z(up, 0.0, v_.dt());
      if (v_.now() - loiter_start_ >= Duration::from_seconds(v_.tun().rtl_loit_time_s)) {
        state_ = v_.tun().rtl_alt_final_m > 0.0 ? State::FinalDescent : State::Land;
      }
      break;
    case State::FinalDescent:
      s.position.input_pos_xy(home, v_.dt());
      s.position.input_pos_vel_z(v_.tun().rtl_alt_final_m - v_.home().ned_m.z(), 0.0, v_.dt());
      break;
    case State::Land:
      break;
  }
  run_position_controllers(yaw_hold_rad_, true);
}

}  // namespace skyweave::autopilot
