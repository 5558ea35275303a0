#include "modes/mode.hpp"

#include <algorithm>
#include <cmath>

namespace skyweave::autopilot {

void Mode::make_safe_ground_handling() {
  ControlStack& s = stack();
  s.motors.set_desired_spool(v_.armed() ? DesiredSpool::GroundIdle : DesiredSpool::ShutDown);
  s.throttle = 0.0;
  s.attitude.reset_to(s.state());
  s.attitude.reset_rate_integrators();
  s.position.init_xy(s.state(), 0.0, 0.0);
  s.position.init_z(s.state(), 0.0, v_.tun().hover_throttle);
}

void Mode::set_wpnav_limits() {
  const Tunables& t = v_.tun();
  stack().position.set_max_speed_accel_xy(t.wp_speed_m_s, t.wp_accel_m_s2);
  stack().position.set_max_speed_accel_z(t.wp_speed_dn_m_s, t.wp_speed_up_m_s, t.wp_accel_z_m_s2);
}

double Mode::land_descent_rate() const {
  const Tunables& t = v_.tun();
  if (v_.alt_above_home_m() > t.land_alt_low_m) {
    return t.land_speed_high_m_s > 0.0 ? t.land_speed_high_m_s : t.wp_speed_dn_m_s;
  }
  return t.land_speed_m_s;
}

void Mode::land_run_vertical_control() {
  ControlStack& s = stack();
  const Tunables& t = v_.tun();
  // descent never slower than the land speed, limited by the (possibly faster) high-altitude speed
  const double rate = land_descent_rate();
  s.position.set_max_speed_accel_z(std::max(rate, t.wp_speed_dn_m_s), t.wp_speed_up_m_s, t.wp_accel_z_m_s2);
  s.position.set_pos_target_z_from_climb_rate(-rate, v_.dt());
  s.throttle = s.position.update_z(s.state(), s.motors.limits(), t.hover_throttle, v_.dt());
}

void Mode::land_run_horizontal_control() {
  ControlStack& s = stack();
  // hold the horizontal target (ArduCopter lets the pilot reposition with LAND_REPOSITION; sticks are centred here)
  s.position.input_vel_accel_xy(Vec2::Zero(), Vec2::Zero(), v_.dt());
}

void Mode::land_run(bool disarm_on_land) {
  ControlStack& s = stack();
  if (!v_.armed() || !v_.auto_armed() || v_.land_complete()) {
    make_safe_ground_handling();
    // ArduCopter disarms once landed and the motors have spooled down to ground idle
    if (disarm_on_land && v_.armed() && v_.land_complete() && s.motors.spool_state() == SpoolState::GroundIdle) {
      v_.disarm("LANDED");
    }
    return;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  land_run_horizontal_control();
  land_run_vertical_control();
  const Vec2 rp = s.position.update_xy(s.state(), v_.yaw_rad(), v_.dt());
  s.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), s.attitude.target_yaw_rad(), false, v_.dt());
}

void Mode::run_position_controllers(double yaw_rad, bool slew_yaw) {
  ControlStack& s = stack();
  const Vec2 rp = s.position.update_xy(s.state(), v_.yaw_rad(), v_.dt());
  s.throttle = s.position.update_z(s.state(), s.motors.limits(), v_.tun().hover_throttle, v_.dt());
  s.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), yaw_rad, slew_yaw, v_.dt());
}

}  // namespace skyweave::autopilot
