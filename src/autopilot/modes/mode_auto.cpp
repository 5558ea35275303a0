// AUTO after ArduCopter mode_auto.cpp / AP_Mission: items run in order from the current one; DO commands run at
// once, NAV commands until complete. Feedback: "Mission: <n> <Cmd>" when an item starts, "Reached command #<n>" and
// MISSION_ITEM_REACHED when a NAV item completes, MISSION_CURRENT on every change. Mission end: hold in the air,
// disarm when landed. Waypoints stop on target unless another waypoint follows without a hold time (then they
// complete on entering WPNAV_RADIUS, a simplification of ArduPilot's S-curve corners).
// Each mission command AUTO knows has one row in kItemHandlers: its name and its start / run (NAV) or do (DO)
// functions, as ArduCopter's ModeAuto::start_command / verify_command dispatch on the MAV_CMD.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "modes/modes.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Altitude of a mission item above home (m): absolute frames (MAV_FRAME_GLOBAL) are converted.
double item_alt_above_home_m(const MissionItem& it, double home_alt_m) {
  return it.frame == mavlink::to_wire(mavlink::MavFrame::Global) ? it.z - home_alt_m : it.z;
}

}  // namespace

/// What AUTO does with one MAV_CMD. NAV rows have start + run and a Step; DO rows have do_item.
struct ModeAuto::ItemHandler {
  uint16_t command;  // MAV_CMD
  const char* name;  // ArduPilot's short name in "Mission: <n> <name>"
  Step step;
  void (ModeAuto::*start)(const MissionItem&);
  void (ModeAuto::*run)();
  /// Runs a DO item at index `seq`; returns the index of the item to run next.
  uint16_t (ModeAuto::*do_item)(uint16_t seq, const MissionItem&);
};

const ModeAuto::ItemHandler* ModeAuto::find_handler(uint16_t command) {
  using mavlink::MavCmd;
  using mavlink::to_wire;
  static constexpr std::array<ItemHandler, 9> kItemHandlers{{
      {to_wire(MavCmd::NavWaypoint), "WP", Step::Waypoint, &ModeAuto::start_waypoint, &ModeAuto::run_waypoint, nullptr},
      {to_wire(MavCmd::NavLoiterUnlim), "LoitUnlim", Step::LoiterUnlim, &ModeAuto::start_loiter_unlim,
       &ModeAuto::run_loiter_unlim, nullptr},
      {to_wire(MavCmd::NavLoiterTurns), "LoitTurns", Step::LoiterTurns, &ModeAuto::start_loiter_turns,
       &ModeAuto::run_loiter_turns, nullptr},
      {to_wire(MavCmd::NavLoiterTime), "LoitTime", Step::LoiterTime, &ModeAuto::start_loiter_time,
       &ModeAuto::run_loiter_time, nullptr},
      {to_wire(MavCmd::NavReturnToLaunch), "RTL", Step::Rtl, &ModeAuto::start_rtl, &ModeAuto::run_rtl, nullptr},
      {to_wire(MavCmd::NavLand), "Land", Step::Land, &ModeAuto::start_land, &ModeAuto::run_land, nullptr},
      {to_wire(MavCmd::NavTakeoff), "Takeoff", Step::Takeoff, &ModeAuto::start_takeoff, &ModeAuto::run_takeoff,
       nullptr},
      {to_wire(MavCmd::DoJump), "Jump", Step::Idle, nullptr, nullptr, &ModeAuto::do_jump},
      {to_wire(MavCmd::DoChangeSpeed), "ChangeSpeed", Step::Idle, nullptr, nullptr, &ModeAuto::do_change_speed},
  }};
  for (const ItemHandler& h : kItemHandlers) {
    if (h.command == command) return &h;
  }
  return nullptr;
}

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
  enter(Step::Idle, nullptr);
  resume_or_restart_mission();
  m.started = false;
  return true;
}

void ModeAuto::resume_or_restart_mission() {
  // resume where the mission was, or start it
  Mission& m = v_.mission();
  if (m.generation != mission_generation_ || m.complete || m.current == 0) {
    mission_generation_ = m.generation;
    m.current = 0;
    m.complete = false;
    m.jump_done.assign(m.items.size(), 0);
  }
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
    ned.z() = v_.home().ned_m.z() - item_alt_above_home_m(it, v_.home().geo.alt_m);
  }
  if (!has_latlon) ned.head<2>() = here.head<2>();
  return ned;
}

void ModeAuto::enter(Step step, const ItemHandler* handler) {
  step_ = step;
  active_ = handler;
}

// --- starting items ---

void ModeAuto::start_item(uint16_t seq) {
  Mission& m = v_.mission();
  seq = run_do_items(seq);
  if (seq >= m.count()) {
    enter(Step::Done, nullptr);
    m.complete = true;
    v_.note_mission_current_changed();
    return;
  }
  start_nav_item(m.items[seq]);
}

uint16_t ModeAuto::run_do_items(uint16_t seq) {
  // run DO commands until a NAV command (or the end); returns the index of that NAV command
  Mission& m = v_.mission();
  while (seq < m.count()) {
    const MissionItem& it = m.items[seq];
    const ItemHandler* h = find_handler(it.command);
    m.current = seq;
    v_.note_mission_current_changed();
    v_.send_text(Severity::Info, "Mission: " + std::to_string(seq) + " " + (h != nullptr ? h->name : "Cmd"));
    if (is_nav_command(it.command)) break;
    // DO commands AUTO does not implement are passed over
    seq = (h != nullptr && h->do_item != nullptr) ? (this->*h->do_item)(seq, it) : static_cast<uint16_t>(seq + 1);
  }
  return seq;
}

void ModeAuto::start_nav_item(const MissionItem& it) {
  reached_ = false;
  hold_s_ = 0.0;
  land_moving_ = false;
  const ItemHandler* h = find_handler(it.command);
  if (h == nullptr || h->start == nullptr) {
    // an unsupported NAV command is skipped, as ArduPilot does with commands it cannot start
    item_complete();
    return;
  }
  enter(h->step, h);
  (this->*h->start)(it);
}

uint16_t ModeAuto::do_jump(uint16_t seq, const MissionItem& it) {
  Mission& m = v_.mission();
  const int target = static_cast<int>(it.param1);
  const int repeat = static_cast<int>(it.param2);
  // repeat < 0 jumps for ever; otherwise at most `repeat` times, then the mission carries on past the jump
  if (target >= 1 && target < m.count() && (repeat < 0 || m.jump_done[seq] < repeat)) {
    ++m.jump_done[seq];
    return static_cast<uint16_t>(target);
  }
  return static_cast<uint16_t>(seq + 1);
}

uint16_t ModeAuto::do_change_speed(uint16_t seq, const MissionItem& it) {
  // param1 SPEED_TYPE (0 air, 1 ground, 2 climb, 3 descent), param2 speed m/s (<= 0: no change)
  const int type = static_cast<int>(it.param1);
  if (it.param2 > 0.0f) {
    if (type == 0 || type == 1) v_.set_speed_override(SpeedAxis::Horizontal, it.param2);
    if (type == 2) v_.set_speed_override(SpeedAxis::Climb, it.param2);
    if (type == 3) v_.set_speed_override(SpeedAxis::Descent, it.param2);
  }
  return static_cast<uint16_t>(seq + 1);
}

void ModeAuto::start_takeoff(const MissionItem& it) {
  const double above_home = item_alt_above_home_m(it, v_.home().geo.alt_m);
  takeoff_.start(v_, std::max(above_home, v_.alt_above_home_m() + 0.1));
}

void ModeAuto::start_waypoint(const MissionItem& it) {
  bool has_latlon = false;
  target_ned_m_ = item_target_ned(it, has_latlon);
  hold_s_ = std::max(0.0f, it.param1);  // param1: hold time, s
}

void ModeAuto::start_loiter_time(const MissionItem& it) {
  bool has_latlon = false;
  target_ned_m_ = item_target_ned(it, has_latlon);
  hold_s_ = std::max(0.0f, it.param1);  // param1: loiter time, s
}

void ModeAuto::start_loiter_unlim(const MissionItem& it) {
  bool has_latlon = false;
  target_ned_m_ = item_target_ned(it, has_latlon);
}

void ModeAuto::start_loiter_turns(const MissionItem& it) {
  bool has_latlon = false;
  target_ned_m_ = item_target_ned(it, has_latlon);
  // param1 turns, param3 radius (m): start at the edge nearest to the vehicle
  circle_.start(target_ned_m_.head<2>(), std::max(1.0, std::fabs(static_cast<double>(it.param3))),
                v_.state().position_ned_m.head<2>());
  circle_total_rad_ = std::max(0.0f, it.param1) * 2.0 * kPi;
}

void ModeAuto::start_land(const MissionItem& it) {
  bool has_latlon = false;
  target_ned_m_ = item_target_ned(it, has_latlon);
  land_moving_ = has_latlon && (target_ned_m_.head<2>() - v_.state().position_ned_m.head<2>()).norm() > 1.0;
  if (!land_moving_) {
    ControlStack& s = stack();
    s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  }
}

void ModeAuto::start_rtl(const MissionItem&) {
  std::string unused;
  rtl_.init(false, unused);
}

// --- completing items ---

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

// --- the loop ---

void ModeAuto::run() {
  if (!ready_to_fly()) {
    make_safe_ground_handling();
    return;
  }
  Mission& m = v_.mission();
  if (!m.started) {
    m.started = true;
    start_item(std::max<uint16_t>(m.current, 1));
  }
  if (run_landed()) return;
  stack().motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  keep_wpnav_limits();
  if (paused_ || active_ == nullptr) {
    hold_position();  // paused, before the first item or after the last
    return;
  }
  (this->*active_->run)();
}

bool ModeAuto::ready_to_fly() {
  if (!v_.armed()) return false;
  // ArduCopter starts the mission once auto_armed (MISSION_START, or the throttle raised)
  if (!v_.auto_armed() && v_.pilot().valid && v_.pilot().throttle > 0.05) v_.set_auto_armed(true);
  return v_.auto_armed();
}

bool ModeAuto::run_landed() {
  if (step_ == Step::Takeoff || step_ == Step::Rtl || !v_.land_complete()) return false;
  make_safe_ground_handling();
  // landed at the end of a landing or of the mission: disarm once the motors are at ground idle
  if ((step_ == Step::Land || step_ == Step::Done) && stack().motors.spool_state() == SpoolState::GroundIdle) {
    if (step_ == Step::Land) item_complete();
    v_.disarm("MISSION");
  }
  return true;
}

void ModeAuto::run_takeoff() {
  takeoff_.run(v_, yaw_rad_);
  if (takeoff_.complete()) item_complete();
}

bool ModeAuto::waypoint_passes_through() const {
  // pass through when another waypoint follows without a hold
  if (hold_s_ > 0.0) return false;
  const Mission& m = v_.mission();
  uint16_t n = static_cast<uint16_t>(m.current + 1);
  while (n < m.count() && !is_nav_command(m.items[n].command)) ++n;
  return n < m.count() && m.items[n].command == mavlink::to_wire(mavlink::MavCmd::NavWaypoint);
}

void ModeAuto::run_waypoint() {
  const Mission& m = v_.mission();
  const MissionItem& it = m.items[m.current];
  const double r = it.param2 > 0.0f ? it.param2 : v_.tun().wp_radius_m;  // param2: acceptance radius, m
  const bool pass = waypoint_passes_through();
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
}

void ModeAuto::run_loiter_time() {
  const double radius = v_.tun().wp_radius_m;
  if (!reached_ && fly_to(target_ned_m_, radius, true)) {
    reached_ = true;
    reached_at_ = v_.now();
  } else if (reached_) {
    fly_to(target_ned_m_, radius, true);
    if (v_.now() - reached_at_ >= Duration::from_seconds(hold_s_)) item_complete();
  }
}

void ModeAuto::run_loiter_unlim() { fly_to(target_ned_m_, v_.tun().wp_radius_m, true); }

void ModeAuto::run_loiter_turns() {
  // fly to the edge first, then move the target around the circle at CIRCLE_RATE
  if (!reached_) {
    const Vec2 edge = circle_.point();
    if (fly_to(Vec3(edge.x(), edge.y(), target_ned_m_.z()), v_.tun().wp_radius_m, true)) reached_ = true;
    return;
  }
  ControlStack& s = stack();
  const double rate = std::clamp(v_.params().get(ParamId::CIRCLE_RATE), -90.0, 90.0) * kPi / 180.0;
  const double step = (rate == 0.0 ? 20.0 * kPi / 180.0 : rate) * v_.dt();
  const Vec2 vel = circle_.advance(step, v_.dt());
  s.position.input_pos_xy(circle_.point(), v_.dt(), vel);
  s.position.input_pos_vel_z(-target_ned_m_.z(), 0.0, v_.dt());
  run_position_controllers(yaw_rad_, true);
  if (circle_.turned_rad >= circle_total_rad_) item_complete();
}

void ModeAuto::run_land() {
  ControlStack& s = stack();
  if (land_moving_) {
    // NAV_LAND with a location: fly there at the current altitude first
    const Vec3 above(target_ned_m_.x(), target_ned_m_.y(), s.state().position_ned_m.z());
    if (fly_to(above, 0.5, true)) land_moving_ = false;
    return;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  land_run_horizontal_control();
  land_run_vertical_control();
  const Vec2 rp = s.position.update_xy(s.state(), v_.heading(), v_.dt());
  s.attitude.input_euler_angle_roll_pitch_yaw(rp.x(), rp.y(), yaw_rad_, true, v_.dt());
}

void ModeAuto::run_rtl() {
  rtl_.run();
  if (!v_.armed()) item_complete();
}

}  // namespace skyweave::autopilot
