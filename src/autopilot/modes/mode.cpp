#include "modes/mode.hpp"

#include <algorithm>
#include <cmath>

#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {

const ModeInfo& Mode::info() const {
  const ModeInfo* info = find_mode_info(static_cast<uint32_t>(number()));
  SKYWEAVE_ASSERT(info != nullptr, "a mode without a row in the mode table");
  return *info;
}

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
  const double xy = v_.speed_overrides().xy_m_s > 0.0 ? v_.speed_overrides().xy_m_s : t.wp_speed_m_s;
  const double up = v_.speed_overrides().up_m_s > 0.0 ? v_.speed_overrides().up_m_s : t.wp_speed_up_m_s;
  const double dn = v_.speed_overrides().dn_m_s > 0.0 ? v_.speed_overrides().dn_m_s : t.wp_speed_dn_m_s;
  stack().position.set_max_speed_accel_xy(xy, t.wp_accel_m_s2);
  stack().position.set_max_speed_accel_z(dn, up, t.wp_accel_z_m_s2);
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
  const Vec2 rp = s.position.update_xy(s.state(), v_.heading(), v_.dt());
  s.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), s.attitude.target_yaw_rad(), false, v_.dt());
}

double Mode::pilot_climb_rate() const {
  const PilotInput& p = v_.pilot();
  if (!p.valid) return 0.0;
  constexpr double kDeadzone = 0.1;  // THR_DZ 100 of 1000
  const double t = std::clamp(p.throttle, 0.0, 1.0);
  if (t > 0.5 + kDeadzone) return (t - 0.5 - kDeadzone) / (0.5 - kDeadzone) * v_.tun().pilot_speed_up_m_s;
  if (t < 0.5 - kDeadzone) return (t - 0.5 + kDeadzone) / (0.5 - kDeadzone) * v_.tun().pilot_speed_dn_m_s;
  return 0.0;
}

void Mode::pilot_lean_and_yaw(double& roll, double& pitch, double& yaw_rate) const {
  const PilotInput& p = v_.pilot();
  const double angle_max = v_.tun().angle_max_rad;
  roll = std::clamp(p.roll, -1.0, 1.0) * angle_max;
  pitch = std::clamp(p.pitch, -1.0, 1.0) * angle_max;
  yaw_rate = std::clamp(p.yaw, -1.0, 1.0) * v_.params().get(ParamId::PILOT_Y_RATE) * 3.14159265358979323846 / 180.0;
}

bool Mode::start_user_takeoff(double alt_m) {
  user_takeoff_active_ = true;
  user_takeoff_alt_m_ = alt_m;
  return true;
}

bool Mode::manual_altitude_ground_logic(double climb_rate) {
  ControlStack& s = stack();
  const Tunables& t = v_.tun();
  if (!v_.armed()) {
    user_takeoff_active_ = false;
    make_safe_ground_handling();
    return false;
  }
  if (!v_.land_complete()) return true;
  const bool taking_off = user_takeoff_active_ || climb_rate > 0.0;
  const bool throttle_zero = !v_.pilot().valid || v_.pilot().throttle <= 0.05;
  if (!taking_off) {
    make_safe_ground_handling();
    s.motors.set_desired_spool(throttle_zero ? DesiredSpool::GroundIdle : DesiredSpool::ThrottleUnlimited);
    return false;
  }
  // take off: full spool, then slew the throttle until the vehicle moves (as AutoTakeoff phases 1-2)
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  if (s.motors.spool_state() != SpoolState::ThrottleUnlimited) {
    s.throttle = 0.0;
    s.position.init_z(s.state(), 0.0, t.hover_throttle);
    s.attitude.reset_to(s.state());
    s.attitude.reset_rate_integrators();
    return false;
  }
  s.throttle = std::clamp(s.throttle + v_.dt() / std::max(t.tkoff_slew_time_s, 0.01), 0.0, 1.0);
  s.position.init_xy(s.state(), 0.0, 0.0);
  s.position.init_z(s.state(), s.throttle, t.hover_throttle);
  s.attitude.reset_rate_integrators();
  s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(0.0, 0.0, 0.0, v_.dt());
  if (s.throttle >= std::min(t.tkoff_thr_max, 0.9) || -s.state().accel_ned_m_s2.z() >= 0.5 * s.position.max_accel_z()) {
    v_.set_land_complete(false);
    v_.set_auto_armed(true);
  }
  return false;
}

void Mode::manual_altitude_vertical(double climb_rate) {
  ControlStack& s = stack();
  const Tunables& t = v_.tun();
  s.position.set_max_speed_accel_z(t.pilot_speed_dn_m_s, t.pilot_speed_up_m_s, t.pilot_accel_z_m_s2);
  if (user_takeoff_active_) {
    const double target_up = user_takeoff_alt_m_ - v_.home().ned_m.z();
    s.position.input_pos_vel_z(target_up, 0.0, v_.dt());
    // the pilot takes over by moving the throttle out of the deadzone, or the climb ends at the target
    if (climb_rate != 0.0 || (std::fabs(s.position.pos_target_z() - target_up) < 0.01 &&
                              std::fabs(s.position.vel_desired_z()) < 0.05)) {
      user_takeoff_active_ = false;
    }
  } else {
    s.position.input_vel_z(climb_rate, v_.dt());
  }
  s.throttle = s.position.update_z(s.state(), s.motors.limits(), t.hover_throttle, v_.dt());
}

void Mode::run_position_controllers(double yaw_rad, bool slew_yaw) {
  ControlStack& s = stack();
  const Vec2 rp = s.position.update_xy(s.state(), v_.heading(), v_.dt());
  s.throttle = s.position.update_z(s.state(), s.motors.limits(), v_.tun().hover_throttle, v_.dt());
  s.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), yaw_rad, slew_yaw, v_.dt());
}

}  // namespace skyweave::autopilot
