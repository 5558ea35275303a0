#include "modes/takeoff.hpp"

#include <algorithm>

#include "vehicle.hpp"

namespace skyweave::autopilot {

void AutoTakeoff::start(Vehicle& v, double alt_m) {
  running_ = true;
  complete_ = false;
  alt_m_ = alt_m;
  hold_ne_m_ = v.state().position_ned_m.head<2>();
}

void AutoTakeoff::run(Vehicle& v, double yaw_rad) {
  ControlStack& s = v.stack();
  const Tunables& t = v.tun();
  const double dt = v.dt();
  const double home_up = v.home().ned_m.z();  // home altitude offset (up = -z)
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);

  // phase 1: motors still spooling up; keep every controller relaxed with zero throttle
  if (s.motors.spool_state() != SpoolState::ThrottleUnlimited) {
    s.throttle = 0.0;
    s.position.init_xy(s.state(), 0.0, 0.0);
    s.position.init_z(s.state(), 0.0, t.hover_throttle);
    s.attitude.reset_to(s.state());
    s.attitude.reset_rate_integrators();
    return;
  }

  // phase 2: on the ground, slew the throttle up until the vehicle moves
  if (v.land_complete()) {
    s.throttle = std::clamp(s.throttle + dt / std::max(t.tkoff_slew_time_s, 0.01), 0.0, 1.0);
    s.position.init_xy(s.state(), 0.0, 0.0);
    s.position.init_z(s.state(), s.throttle, t.hover_throttle);
    s.attitude.reset_rate_integrators();
    s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(0.0, 0.0, 0.0, dt);
    const double accel_up = -s.state().accel_ned_m_s2.z();
    if (s.throttle >= std::min(t.tkoff_thr_max, 0.9) || accel_up >= 0.5 * s.position.max_accel_z()) {
      v.set_land_complete(false);
    }
    return;
  }

  // phase 3: climb to the target altitude, holding position
  s.position.input_vel_accel_xy(Vec2::Zero(), Vec2::Zero(), dt);
  const double target_up = alt_m_ - home_up;  // altitude relative to the start point
  s.position.input_pos_vel_z(target_up, 0.0, dt);
  const Vec2 rp = s.position.update_xy(s.state(), v.heading(), dt);
  s.throttle = s.position.update_z(s.state(), s.motors.limits(), t.hover_throttle, dt);
  s.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), yaw_rad, true, dt);

  const double speed_up = s.position.max_speed_up();
  const double stop_dist = 0.5 * (0.1 * speed_up) * (0.1 * speed_up) / s.position.max_accel_z();
  const bool reached_alt = s.position.pos_target_z() >= target_up - stop_dist;
  const bool reached_rate = s.position.vel_desired_z() < 0.1 * speed_up;
  complete_ = reached_alt && reached_rate;
}

}  // namespace skyweave::autopilot
