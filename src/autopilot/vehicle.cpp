#include "vehicle.hpp"

#include "skyweave/autopilot/param_check.hpp"

#include <algorithm>
#include <cmath>

#include "modes/modes.hpp"
#include "params_apply.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAirborneAltM = 0.2;  // lift-off (the TAKEOFF flight event) is counted above this height
// ArduCopter config.h ARMING_DELAY_SEC: for 2 s after arming the motor interlock stays off (Copter::motors_output),
// so the motors are held shut down (AP_MotorsMulticopter::output_logic) before they start spooling
constexpr double kArmingDelayS = 2.0;
// ArduCopter reads its battery monitor at 10 Hz (Copter.cpp scheduler table: SCHED_TASK_CLASS(AP_BattMonitor,
// &copter.battery, read, 10, ...)) and each read counts the current it measures over the time since the previous
// one (AP_BattMonitor_Backend::update_consumed). The pack and its rotor power model follow that rate: evaluated every
// loop they cost a seventh of a swarm run's instructions (issue 12) for the same energy within 0.01 % (fly-mission,
// stadium-coverage, three-mav).
constexpr double kBatteryReadHz = 10.0;

// an exhausted pack stops the motors wherever the vehicle is (no failsafe configured, or it acted too late); out of
// line so that update_sensors, run every loop, needs no frame for the strings
[[gnu::noinline]] void stop_on_empty_battery(Vehicle& v) {
  v.send_text(Severity::Critical, "Battery 1 is empty");
  v.record_event("BATTERY_EMPTY", v.mode().name());
  v.disarm("BATTERY_EMPTY");
}

// the loop's rare outcomes out of line, so that the inlined checks need no frame for the strings
[[gnu::noinline]] void disarm_after_delay(Vehicle& v) { v.disarm("DISARM_DELAY"); }
[[gnu::noinline]] void record_lift_off_or_landing(Vehicle& v, bool airborne) {
  v.record_event(airborne ? "TAKEOFF" : "LAND", v.mode().name());
}

}  // namespace

Vehicle::Vehicle(const CopterConfig& config)
    : sysid_(config.sysid),
      frame_(config.home),
      dt_s_(1.0 / config.loop_rate_hz),
      ekf_warmup_ns_(static_cast<int64_t>(std::llround(config.ekf_warmup_s * 1e9))),
      companion_failsafe_(config.companion_failsafe),
      battery_(config.battery),
      baro_(config.sensor_seed),
      start_alt_amsl_m_(config.home.alt_m) {
  if (!(config.loop_rate_hz > 0.0) || !std::isfinite(config.loop_rate_hz)) {
    throw ConfigError("copter: loop_rate_hz must be positive");
  }
  if (!(config.ekf_warmup_s >= 0.0) || config.ekf_warmup_s > 3600.0) throw ConfigError("copter: ekf_warmup_s must be in [0, 3600]");
  params_.set_internal(ParamId::SCHED_LOOP_RATE, config.loop_rate_hz);
  params_.set_internal(ParamId::SYSID_THISMAV, config.sysid);
  // the monitor configured for the simulated pack (CopterConfig::battery); the scenario's parameters still win
  params_.set_internal(ParamId::BATT_CAPACITY, std::round(config.battery.capacity_mah));
  params_.set_internal(ParamId::BATT_LOW_VOLT, 3.5 * config.battery.cells);
  for (const auto& [name, value] : config.param_overrides) {
    // the scenario loader reports these with file and line (param_override_problem); this guards direct users
    if (const auto problem = param_override_problem(name, value)) throw ConfigError("copter: " + *problem);
    params_.set(*params_.find(name), value);
  }
  // physics at >= 400 Hz in whole substeps of the loop: one per period at the default 400 Hz. SITL's 1200 Hz flew the
  // same within 1 mm and 0.05 deg (three-MAV run; ControlStack.PhysicsAt400HzFliesLike1200Hz) for three times the
  // physics cost, a quarter of all the instructions of a swarm run (issue 12)
  stack_.physics_substeps = std::max(1, static_cast<int>(std::lround(400.0 / config.loop_rate_hz)));
  battery_period_loops_ = std::max(1, static_cast<int>(std::lround(config.loop_rate_hz / kBatteryReadHz)));
  land_.set_period(dt_s_);
  stack_.dynamics.reset(Vec3::Zero(), config.initial_yaw_deg * kPi / 180.0);
  stack_.attitude.reset_to(stack_.state());
  euler_ = euler_from_quaternion(stack_.state().attitude);
  heading_ = Heading::from_attitude(stack_.state().attitude);
  current_a_ = battery_.current_a();
  voltage_v_ = battery_.voltage_v();
  battery_empty_ = battery_.empty();
  home_.geo = config.home;
  home_.ned_m = Vec3::Zero();
  home_.set = true;
  refresh_tunables();
  modes_ = make_modes(*this);
  mode_ = find_mode(static_cast<uint32_t>(ModeNumber::Stabilize));
}

Vehicle::~Vehicle() = default;

Mode* Vehicle::find_mode(uint32_t number) {
  // modes_ holds one mode per mode-table row, in table order
  const ModeInfo* info = find_mode_info(number);
  if (info == nullptr) return nullptr;
  return modes_[static_cast<size_t>(info - mode_table().data())].get();
}

uint32_t Vehicle::mode_number() const { return static_cast<uint32_t>(mode_->number()); }
const char* Vehicle::current_mode_name() const { return mode_->name(); }


void Vehicle::refresh_tunables() {
  // (the loop calls this only when the generation moved)
  params_generation_ = params_.generation();
  apply_params(params_, stack_, tun_);
  using P = ParamId;
  stack_.angle_boost = params_.get_int(P::ATC_ANGLE_BOOST) != 0;  // (only the vehicle sets it)
  loop_params_.gcs_enabled = params_.get_int(P::FS_GCS_ENABLE) != 0;
  loop_params_.gcs_timeout = Duration::from_seconds(params_.get(P::FS_GCS_TIMEOUT));
  loop_params_.fence_enabled = params_.get_int(P::FENCE_ENABLE) != 0;
  loop_params_.disarm_delay = Duration::from_seconds(tun_.disarm_delay_s);
  battery_check_pending_ = true;  // the battery failsafe's thresholds may have changed
  recheck_failsafes();            // and the GCS and fence checks' parameters
}

void Vehicle::send_text(Severity severity, std::string text) { texts_.push_back({severity, std::move(text)}); }

void Vehicle::record_event(std::string kind, std::string detail) {
  events_.push_back({now_, std::move(kind), std::move(detail)});
}

void Vehicle::set_land_complete(bool v) { land_.set_land_complete(v); }

bool Vehicle::set_home(const GeoPoint& geo) {
  const Vec3 ned = frame_.to_ned(geo);
  if (!std::isfinite(ned.norm()) || ned.head<2>().norm() > 50000.0) return false;
  home_.geo = geo;
  home_.ned_m = ned;
  home_.set = true;
  return true;
}

void Vehicle::set_home_to_current() {
  // home is on the ground under the vehicle: the start point's ground level is z = 0
  Vec3 p = state().position_ned_m;
  p.z() = std::min(p.z(), 0.0);
  home_.ned_m = p;
  home_.geo = frame_.to_geo(p);
  home_.set = true;
}

bool Vehicle::arm(ArmMethod method, bool force) {
  if (armed()) return true;
  // pre-arm checks first (AP_Arming::arm runs pre_arm_checks before arm_checks); the simulated EKF's start-up is the
  // only position check that can fail here
  if (!force && !position_estimate_ok()) {
    send_text(Severity::Critical, "PreArm: Need Position Estimate");
    return false;
  }
  if (!force && !mode_->allows_arming(method)) {
    send_text(Severity::Critical, "Arm: Mode not armable");
    return false;
  }
  if (!force && mode_->has_manual_throttle() && pilot_.valid && pilot_.throttle > 0.05) {
    send_text(Severity::Critical, "Arm: Throttle too high");
    return false;
  }
  // home resets to the current position on arming (ArduCopter AP_Arming_Copter::arm, set_home_to_current_location)
  set_home_to_current();
  note_home_changed();
  stack_.motors.set_armed(true);
  stack_.motors.set_desired_spool(DesiredSpool::GroundIdle);
  stack_.attitude.reset_to(state());
  stack_.attitude.reset_rate_integrators();
  land_.set_land_complete(true);
  auto_armed_ = false;
  auto_disarm_begin_ = now_;
  // (now - armed at > ARMING_DELAY_SEC <=> now >= armed at + ARMING_DELAY_SEC + 1 ns)
  interlock_at_ = now_ + Duration::ns(static_cast<int64_t>(kArmingDelayS * 1e9) + 1);
  stack_.motors.set_interlock(false);
  send_text(Severity::Info, "Arming motors");
  record_event("ARM", mode_->name());
  state_changed_ = true;
  return true;
}

void Vehicle::disarm(const std::string& reason) {
  if (!armed()) return;
  stack_.motors.set_armed(false);
  interlock_at_ = SimTime::max();
  stack_.throttle = 0.0;
  speed_overrides_ = SpeedOverrides{};
  auto_armed_ = false;
  land_.set_land_complete(true);
  send_text(Severity::Info, "Disarming motors");
  record_event("DISARM", reason);
  state_changed_ = true;
}

bool Vehicle::set_mode(uint32_t number, ModeReason /*reason*/) {
  if (number == mode_number()) return true;
  Mode* next = find_mode(number);
  if (next == nullptr) {
    send_text(Severity::Warning, "No such mode");
    return false;
  }
  // disarmed, any mode may be selected; arming checks decide later (ArduCopter ignore_checks)
  std::string reason;
  if (!next->init(!armed(), reason)) {
    send_text(Severity::Warning, std::string("Mode change to ") + next->name() + " failed: " +
                                     (reason.empty() ? "init failed" : reason));
    return false;
  }
  mode_->exit();
  mode_ = next;
  record_event("MODE", mode_->name());
  state_changed_ = true;
  return true;
}

bool Vehicle::throttle_mix_min() const {
  if (mode_->has_manual_throttle()) return !pilot_.valid || pilot_.throttle <= 0.05;
  return mode_->is_landing() || stack_.position.vel_desired_z() < 0.0;
}

int Vehicle::battery_remaining_pct() const {
  const double cap = params_.get(ParamId::BATT_CAPACITY);
  if (cap <= 0.0) return -1;
  return static_cast<int>(std::clamp(std::round(100.0 * (1.0 - consumed_mah_ / cap)), 0.0, 100.0));
}

// The loop's housekeeping after the physics: inline in update (each was a call of its own; issue 12). Each works out
// only what its case reads: a hovering vehicle's loop is a few compares here.
inline void Vehicle::update_land_detector() {
  const Vec3& accel = state().accel_ned_m_s2;
  if (!armed()) {
    land_.update_disarmed(accel);
  } else if (land_.land_complete()) {
    // the take-off inputs; is_taking_off (a virtual call) matters only with a flying throttle
    const bool flying_throttle = stack_.motors.spool_state() == SpoolState::ThrottleUnlimited &&
                                 stack_.motors.throttle_out() > 0.5 * tun_.hover_throttle && !mode_->is_taking_off();
    land_.update_landed(accel, flying_throttle);
  } else {
    // the landing inputs; the throttle mix (virtual calls into the mode) only with the motors at their lower limit
    const bool throttle_at_min = stack_.motors.limits().throttle_lower && throttle_mix_min();
    land_.update_flying(accel, throttle_at_min, -state().velocity_ned_m_s.z());
  }
}

inline void Vehicle::update_auto_disarm() {
  // ArduCopter auto_disarm_check: landed with the throttle low for DISARM_DELAY seconds (the flying vehicle's
  // condition, not landed, first)
  if (land_.land_complete() && armed() && !(tun_.disarm_delay_s <= 0.0) && (!pilot_.valid || pilot_.throttle <= 0.05)) {
    if (now_ - auto_disarm_begin_ >= loop_params_.disarm_delay) disarm_after_delay(*this);
  } else {
    auto_disarm_begin_ = now_;
  }
}

inline void Vehicle::update_sensors() {
  if (--sensor_countdown_ == 0) battery_due();
  baro_.update(now_, start_alt_amsl_m_ - state().position_ned_m.z());
}

void Vehicle::battery_due() {
  // the battery monitor's read every battery_period_loops_ (the first loop reads at once)
  battery_loops_pending_ += sensor_countdown_loops_;
  if (battery_loops_pending_ >= battery_read_after_loops_) read_battery();
  // the pack empties only in a read, but a vehicle may be armed while it is empty: from then on every loop checks
  if (battery_empty_ && armed()) stop_on_empty_battery(*this);
  sensor_countdown_loops_ = battery_empty_ ? 1 : battery_read_after_loops_ - battery_loops_pending_;
  sensor_countdown_ = sensor_countdown_loops_;
}

inline void Vehicle::update_flight_events() {
  const QuadState& s = state();
  const bool change = airborne_ ? s.on_ground : !s.on_ground && -s.position_ned_m.z() > kAirborneAltM;
  if (change) {
    airborne_ = !airborne_;
    record_lift_off_or_landing(*this, airborne_);
  }
}

void Vehicle::run_loop() {
  if (params_generation_ != params_.generation()) refresh_tunables();
  if (now_ >= failsafe_check_due_) update_failsafes();
  mode_->run();
  update_motor_interlock();
  stack_.run(dt_s_);
  euler_stale_ = true;  // euler() works them out from the attitude on first use
  heading_ = Heading::from_attitude(stack_.state().attitude);
  update_land_detector();
  update_auto_disarm();
  update_sensors();
  update_flight_events();
}

void Vehicle::update_motor_interlock() { stack_.motors.set_interlock(now_ >= interlock_at_); }

void Vehicle::read_battery() {
  battery_read_after_loops_ = battery_period_loops_;
  // the pack delivers the power the rotors draw now for the loops since the last read (AP_BattMonitor: current at the
  // read x the time since the previous read); the monitor counts mAh against BATT_CAPACITY
  battery_.draw(power_.electrical_power_w(state()), battery_loops_pending_ * dt_s_);
  battery_loops_pending_ = 0;
  current_a_ = battery_.current_a();
  voltage_v_ = battery_.voltage_v();
  consumed_mah_ = battery_.consumed_mah();
  battery_empty_ = battery_.empty();
  battery_check_pending_ = true;  // the battery failsafe sees the new reading
  recheck_failsafes();
}

}  // namespace skyweave::autopilot
