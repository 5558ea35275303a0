// AUTO after ArduCopter mode_auto.cpp / AP_Mission: items run in order from the current one; DO commands run at
// once, NAV commands until complete. Feedback: "Mission: <n> <Cmd>" when an item starts, "Reached command #<n>" and
// MISSION_ITEM_REACHED when a NAV item completes, MISSION_CURRENT on every change. Mission end: hold in the air,
// disarm when landed. Waypoints stop on target unless another waypoint follows without a hold time (then they
// complete on entering WPNAV_RADIUS, a simplification of ArduPilot's S-curve corners).
#include <algorithm>
#include <cmath>
#include <string>

#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* command_name(uint16_t c) {
  switch (c) {
    case cmd::kNavWaypoint: return "WP";
    case cmd::kNavLoiterUnlim: return "LoitUnlim";
    case cmd::kNavLoiterTurns: return "LoitTurns";
    case cmd::kNavLoiterTime: return "LoitTime";
    case cmd::kNavReturnToLaunch: return "RTL";
    case cmd::kNavLand: return "Land";
    case cmd::kNavTakeoff: return "Takeoff";
    case cmd::kDoJump: return "Jump";
    case cmd::kDoChangeSpeed: return "ChangeSpeed";
    default: return "Cmd";
  }
}

}  // namespace

bool ModeAuto::init(bool ignore_checks, std::string& reason) {
  Mission& m = v_.mission();
  if (!m.has_nav() && !ignore_checks) {
    reason = "no mission";
    return false;
  }
  if (v_.armed() && v_.land_complete() && !m.starts_with_takeoff()) {
    v_.send_text(Severity::Critical, "Auto: Missing Takeoff Cmd");
    reason = "Missing Takeoff Cmd";
    return false;
  }
  ControlStack& s = stack();
  set_wpnav_limits();
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  yaw_rad_ = s.attitude.target_yaw_rad();
  paused_ = false;
  step_ = Step::Idle;
  // resume where the mission was, or start it
  if (m.generation != mission_generation_ || m.complete || m.current == 0) {
    mission_generation_ = m.generation;
    m.current = 0;
    m.complete = false;
    m.jump_done.assign(m.items.size(), 0);
  }
  m.started = false;
  return true;
}

bool ModeAuto::set_current(uint16_t seq) {
  Mission& m = v_.mission();
  if (seq >= m.count()) return false;
  m.current = seq;
  m.complete = false;
  v_.note_mission_current_changed();
  if (&v_.mode() == this && m.started) start_item(std::max<uint16_t>(seq, 1));
  return true;
}

bool ModeAuto::pause() {
  if (paused_) return true;
  paused_ = true;
  return true;
}

bool ModeAuto::resume() {
  paused_ = false;
  return true;
}

Vec3 ModeAuto::item_target_ned(const MissionItem& it, bool& has_latlon) const {
  const Vec3 here = v_.state().position_ned_m;
  has_latlon = !(it.x == 0.0 && it.y == 0.0);
  Vec3 ned = here;
  if (has_latlon) ned = v_.to_ned(GeoPoint{it.x, it.y, v_.home().geo.alt_m});
  // altitude 0 keeps the current altitude (ArduPilot: 0 lat/lon/alt = current)
  if (it.z == 0.0f && !has_latlon) {
    ned.z() = here.z();
  } else {
    const double above_home = it.frame == 0 ? it.z - v_.home().geo.alt_m : it.z;
    ned.z() = v_.home().ned_m.z() - above_home;
  }
  if (!has_latlon) ned.head<2>() = here.head<2>();
  return ned;
}

void ModeAuto::start_item(uint16_t seq) {
  Mission& m = v_.mission();
  // run DO commands until a NAV command (or the end)
  while (seq < m.count()) {
    const MissionItem& it = m.items[seq];
    m.current = seq;
    v_.note_mission_current_changed();
    v_.send_text(Severity::Info, "Mission: " + std::to_string(seq) + " " + command_name(it.command));
    if (is_nav_command(it.command)) break;
    if (it.command == cmd::kDoJump) {
      const int target = static_cast<int>(it.param1);
      const int repeat = static_cast<int>(it.param2);
      if (target >= 1 && target < m.count() && (repeat < 0 || m.jump_done[seq] < repeat)) {
        ++m.jump_done[seq];
        seq = static_cast<uint16_t>(target);
        continue;
      }
    } else if (it.command == cmd::kDoChangeSpeed) {
      const int type = static_cast<int>(it.param1);
      if (it.param2 > 0.0f) {
        if (type == 0 || type == 1) v_.set_speed_override(SpeedAxis::Horizontal, it.param2);
        if (type == 2) v_.set_speed_override(SpeedAxis::Climb, it.param2);
        if (type == 3) v_.set_speed_override(SpeedAxis::Descent, it.param2);
      }
    }
    ++seq;
  }
  if (seq >= m.count()) {
    step_ = Step::Done;
    m.complete = true;
    v_.note_mission_current_changed();
    return;
  }
  const MissionItem& it = m.items[seq];
  bool has_latlon = false;
  reached_ = false;
  hold_s_ = 0.0;
  land_moving_ = false;
  switch (it.command) {
    case cmd::kNavTakeoff: {
      const double above_home = it.frame == 0 ? it.z - v_.home().geo.alt_m : it.z;
      step_ = Step::Takeoff;
      takeoff_.start(v_, std::max(above_home, v_.alt_above_home_m() + 0.1));
      break;
    }
    case cmd::kNavWaypoint:
      step_ = Step::Waypoint;
      target_ned_m_ = item_target_ned(it, has_latlon);
      hold_s_ = std::max(0.0f, it.param1);
      break;
    case cmd::kNavLoiterTime:
      step_ = Step::LoiterTime;
      target_ned_m_ = item_target_ned(it, has_latlon);
      hold_s_ = std::max(0.0f, it.param1);
      break;
    case cmd::kNavLoiterUnlim:
      step_ = Step::LoiterUnlim;
      target_ned_m_ = item_target_ned(it, has_latlon);
      break;
    case cmd::kNavLoiterTurns: {
      step_ = Step::LoiterTurns;
      target_ned_m_ = item_target_ned(it, has_latlon);
      // start at the edge nearest to the vehicle
      circle_.start(target_ned_m_.head<2>(), std::max(1.0, std::fabs(static_cast<double>(it.param3))),
                    v_.state().position_ned_m.head<2>());
      circle_total_rad_ = std::max(0.0f, it.param1) * 2.0 * kPi;
      break;
    }
    case cmd::kNavLand:
      step_ = Step::Land;
      target_ned_m_ = item_target_ned(it, has_latlon);
      land_moving_ = has_latlon && (target_ned_m_.head<2>() - v_.state().position_ned_m.head<2>()).norm() > 1.0;
      if (!land_moving_) {
        std::string unused;
        ControlStack& s = stack();
        s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
      }
      break;
    case cmd::kNavReturnToLaunch: {
      step_ = Step::Rtl;
      std::string unused;
      rtl_.init(false, unused);
      break;
    }
    default:
      // an unsupported NAV command is skipped, as ArduPilot does with commands it cannot start
      item_complete();
      break;
  }
}

void ModeAuto::item_complete() {
  Mission& m = v_.mission();
  const uint16_t seq = m.current;
  v_.send_text(Severity::Info, "Reached command #" + std::to_string(seq));
  v_.note_item_reached(seq);
  advance();
}

void ModeAuto::advance() { start_item(static_cast<uint16_t>(v_.mission().current + 1)); }

bool ModeAuto::fly_to(const Vec3& target, double radius_m, bool stop_at_target) {
  ControlStack& s = stack();
  s.position.input_pos_xy(target.head<2>(), v_.dt());
  s.position.input_pos_vel_z(-target.z(), 0.0, v_.dt());
  // WP_YAW_BEHAVIOR: face the direction of travel while moving
  const Vec2& vd = s.position.vel_desired_xy();
  if (v_.params().get_int(ParamId::WP_YAW_BEHAVIOR) != 0 && vd.norm() > 0.05 * s.position.max_speed_xy()) {
    yaw_rad_ = std::atan2(vd.y(), vd.x());
  }
  run_position_controllers(yaw_rad_, true);
  const Vec3 here = s.state().position_ned_m;
  const bool inside = (here.head<2>() - target.head<2>()).norm() <= radius_m && std::fabs(here.z() - target.z()) < 1.0;
  if (!stop_at_target) return inside;
  const bool target_arrived = (s.position.pos_target_xy() - target.head<2>()).norm() < 0.01 &&
                              std::fabs(s.position.pos_target_z() + target.z()) < 0.01 &&
                              s.position.vel_desired_xy().norm() < 0.05;
  return inside && target_arrived;
}

void ModeAuto::hold_position() {
  ControlStack& s = stack();
  s.position.input_vel_accel_xy(Vec2::Zero(), Vec2::Zero(), v_.dt());
  s.position.input_vel_z(0.0, v_.dt());
  run_position_controllers(yaw_rad_, true);
}

void ModeAuto::run() {
  Mission& m = v_.mission();
  ControlStack& s = stack();
  if (!v_.armed()) {
    make_safe_ground_handling();
    return;
  }
  // ArduCopter starts the mission once auto_armed (MISSION_START, or the throttle raised)
  if (!v_.auto_armed() && v_.pilot().valid && v_.pilot().throttle > 0.05) v_.set_auto_armed(true);
  if (!v_.auto_armed()) {
    make_safe_ground_handling();
    return;
  }
  if (!m.started) {
    m.started = true;
    start_item(std::max<uint16_t>(m.current, 1));
  }
  if (step_ != Step::Takeoff && step_ != Step::Rtl && v_.land_complete()) {
    make_safe_ground_handling();
    // landed at the end of a landing or of the mission: disarm once the motors are at ground idle
    if ((step_ == Step::Land || step_ == Step::Done) && s.motors.spool_state() == SpoolState::GroundIdle) {
      if (step_ == Step::Land) item_complete();
      v_.disarm("MISSION");
    }
    return;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  set_wpnav_limits();
  if (paused_) {
    hold_position();
    return;
  }
  const double radius = v_.tun().wp_radius_m;
  switch (step_) {
    case Step::Idle:
    case Step::Done:
      hold_position();
      break;
    case Step::Takeoff:
      takeoff_.run(v_, yaw_rad_);
      if (takeoff_.complete()) item_complete();
      break;
    case Step::Waypoint: {
      const MissionItem& it = m.items[m.current];
      const double r = it.param2 > 0.0f ? it.param2 : radius;
      // pass through when another waypoint follows without a hold
      bool pass = hold_s_ <= 0.0;
      if (pass) {
        uint16_t n = static_cast<uint16_t>(m.current + 1);
        while (n < m.count() && !is_nav_command(m.items[n].command)) ++n;
        pass = n < m.count() && m.items[n].command == cmd::kNavWaypoint;
      }
      if (!reached_ && fly_to(target_ned_m_, r, !pass)) {
        reached_ = true;
        reached_at_ = v_.now();
      }
      if (reached_ && pass) {
        item_complete();
      } else if (reached_ && v_.now() - reached_at_ >= Duration::from_seconds(hold_s_)) {
        item_complete();
      } else if (reached_) {
        fly_to(target_ned_m_, r, true);
      }
      break;
    }
    case Step::LoiterTime:
      if (!reached_ && fly_to(target_ned_m_, radius, true)) {
        reached_ = true;
        reached_at_ = v_.now();
      } else if (reached_) {
        fly_to(target_ned_m_, radius, true);
        if (v_.now() - reached_at_ >= Duration::from_seconds(hold_s_)) item_complete();
      }
      break;
    case Step::LoiterUnlim:
      fly_to(target_ned_m_, radius, true);
      break;
    case Step::LoiterTurns: {
      // move the target around the circle at CIRCLE_RATE once on the edge
      const Vec2 edge = circle_.point();
      if (!reached_) {
        if (fly_to(Vec3(edge.x(), edge.y(), target_ned_m_.z()), radius, true)) reached_ = true;
        break;
      }
      const double rate = std::clamp(v_.params().get(ParamId::CIRCLE_RATE), -90.0, 90.0) * kPi / 180.0;
      const double step = (rate == 0.0 ? 20.0 * kPi / 180.0 : rate) * v_.dt();
      const Vec2 vel = circle_.advance(step, v_.dt());
      s.position.input_pos_xy(circle_.point(), v_.dt(), vel);
      s.position.input_pos_vel_z(-target_ned_m_.z(), 0.0, v_.dt());
      run_position_controllers(yaw_rad_, true);
      if (circle_.turned_rad >= circle_total_rad_) item_complete();
      break;
    }
    case Step::Land:
      if (land_moving_) {
        const Vec3 above(target_ned_m_.x(), target_ned_m_.y(), s.state().position_ned_m.z());
        if (fly_to(above, 0.5, true)) land_moving_ = false;
      } else {
        s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
        land_run_horizontal_control();
        land_run_vertical_control();
        const Vec2 rp = s.position.update_xy(s.state(), v_.yaw_rad(), v_.dt());
        s.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), yaw_rad_, true, v_.dt());
      }
      break;
    case Step::Rtl:
      rtl_.run();
      if (!v_.armed()) item_complete();
      break;
  }
}

}  // namespace skyweave::autopilot
