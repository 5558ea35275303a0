// Failsafes after ArduCopter events.cpp / AP_BattMonitor / AC_Fence: battery (BATT_LOW_VOLT for
// BATT_LOW_TIMER, or BATT_LOW_MAH / BATT_CRT_MAH left; action BATT_FS_LOW_ACT / BATT_FS_CRT_ACT), ground-station
// heartbeat loss (FS_GCS_ENABLE, FS_GCS_TIMEOUT, FS_OPTIONS bit 4 keeps pilot-controlled modes flying) and the cylinder
// fence (FENCE_ENABLE, FENCE_TYPE alt/circle, FENCE_RADIUS, FENCE_ALT_MAX, FENCE_ACTION), and skyweave's lost-companion
// failsafe (CopterConfig::companion_failsafe: the GCS check watching the onboard computer's HEARTBEAT). Landed and
// armed, a failsafe disarms; in the air it switches mode. While any is active HEARTBEAT reports CRITICAL.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "modes/mode.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

/// ArduCopter failsafe_gcs_check's condition: enabled, a HEARTBEAT seen once, and silence longer than the timeout.
bool heartbeat_lost(bool enabled, const std::optional<SimTime>& last, SimTime now, Duration timeout) {
  return enabled && last && now - *last > timeout;
}

/// The first time at which heartbeat_lost turns true (SimTime::max() for never): now - last > timeout <=>
/// now >= last + timeout + 1 ns, saturated at the end of time.
SimTime heartbeat_lost_at(bool enabled, const std::optional<SimTime>& last, Duration timeout) {
  if (!enabled || !last) return SimTime::max();
  int64_t due_ns = 0;
  if (__builtin_add_overflow(last->count_ns(), timeout.count_ns(), &due_ns) ||
      __builtin_add_overflow(due_ns, int64_t{1}, &due_ns)) {
    return timeout.count_ns() > 0 ? SimTime::max() : SimTime::from_ns(INT64_MIN);
  }
  return SimTime::from_ns(due_ns);
}

std::string format_voltage(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

void Vehicle::failsafe_action(int action, const char* what) {
  record_event("FAILSAFE", what);
  state_changed_ = true;
  if (!armed()) return;
  if (land_complete()) {
    disarm(std::string("FAILSAFE_") + what);
    return;
  }
  auto rtl_or_land = [&] {
    if (!set_mode(static_cast<uint32_t>(ModeNumber::Rtl), ModeReason::Failsafe)) {
      set_mode(static_cast<uint32_t>(ModeNumber::Land), ModeReason::Failsafe);
    }
  };
  switch (action) {
    case 1:  // land (battery) / RTL (GCS, fence)
      if (std::string(what) == "BATTERY") {
        set_mode(static_cast<uint32_t>(ModeNumber::Land), ModeReason::Failsafe);
      } else {
        rtl_or_land();
      }
      break;
    case 2:  // RTL
    case 3:  // SmartRTL or RTL
    case 6:  // DO_LAND_START or RTL
      rtl_or_land();
      break;
    case 4:  // SmartRTL or land
    case 5:  // land (GCS) / terminate (battery)
      if (action == 5 && std::string(what) == "BATTERY") {
        disarm("FAILSAFE_TERMINATE");
      } else {
        set_mode(static_cast<uint32_t>(ModeNumber::Land), ModeReason::Failsafe);
      }
      break;
    case 7:  // brake or land
      if (!set_mode(static_cast<uint32_t>(ModeNumber::Brake), ModeReason::Failsafe)) {
        set_mode(static_cast<uint32_t>(ModeNumber::Land), ModeReason::Failsafe);
      }
      break;
    default:
      break;
  }
}

void Vehicle::update_failsafes() {
  // The GCS, fence and companion checks act only when their condition differs from their flag (a new event or a
  // clearance), so each is entered only then: most loops this is three compares, not three calls.
  // the battery check's early-out here, where it is inlined (a call costs its frame: about half the check)
  const uint32_t flags_before = failsafe_flags_;
  constexpr uint32_t kBatteryFlags = kFailsafeBatteryLow | kFailsafeBatteryCritical;
  if (battery_check_pending_ || (failsafe_flags_ & kBatteryFlags) != battery_flags_seen_ || now_ >= battery_check_due_) {
    update_battery_failsafe();
  }
  // (the parameters as refresh_tunables left them this loop)
  const bool gcs_lost = heartbeat_lost(loop_params_.gcs_enabled, last_gcs_heartbeat_, now_, loop_params_.gcs_timeout);
  if (gcs_lost != ((failsafe_flags_ & kFailsafeGcs) != 0)) update_gcs_failsafe();
  if (loop_params_.fence_enabled || (failsafe_flags_ & kFailsafeFence) != 0) update_fence_failsafe();
  const bool companion_lost = heartbeat_lost(companion_failsafe_.action != CompanionFailsafe::Action::Off,
                                             last_companion_heartbeat_, now_, companion_failsafe_.timeout);
  if (companion_lost != ((failsafe_flags_ & kFailsafeCompanion) != 0)) update_companion_failsafe();
  // a flag that changed here is an input of the next loop's checks (the battery check compares its flags)
  failsafe_check_due_ = failsafe_flags_ != flags_before || battery_check_pending_ ? kCheckNow : next_failsafe_change();
}

SimTime Vehicle::next_failsafe_change() const {
  // the fence follows the position: checked every loop while it is on or its flag is set
  if (loop_params_.fence_enabled || (failsafe_flags_ & kFailsafeFence) != 0) return kCheckNow;
  // a lost heartbeat stays lost until one arrives (gcs_heartbeat, companion_heartbeat call recheck_failsafes): only
  // a check whose flag is clear can change with time alone
  SimTime due = battery_check_due_;
  if ((failsafe_flags_ & kFailsafeGcs) == 0) {
    due = std::min(due, heartbeat_lost_at(loop_params_.gcs_enabled, last_gcs_heartbeat_, loop_params_.gcs_timeout));
  }
  if ((failsafe_flags_ & kFailsafeCompanion) == 0) {
    due = std::min(due, heartbeat_lost_at(companion_failsafe_.action != CompanionFailsafe::Action::Off,
                                          last_companion_heartbeat_, companion_failsafe_.timeout));
  }
  return due;
}

Vehicle::BatteryState Vehicle::battery_state() {
  using P = ParamId;
  const double left_mah = params_.get(P::BATT_CAPACITY) - consumed_mah_;
  const double low_volt = params_.get(P::BATT_LOW_VOLT);
  if (low_volt > 0.0 && voltage_v_ < low_volt) {
    if (!batt_low_voltage_since_) batt_low_voltage_since_ = now_;
  } else {
    batt_low_voltage_since_.reset();
  }
  // the voltage must stay low for BATT_LOW_TIMER; the critical voltage counts only once that is so
  const Duration low_timer = Duration::from_seconds(params_.get(P::BATT_LOW_TIMER));
  const bool low_by_volt = batt_low_voltage_since_ && now_ - *batt_low_voltage_since_ >= low_timer;
  // the one change time alone brings: the low voltage's timer running out (now - since >= timer <=> now >= due)
  battery_check_due_ = batt_low_voltage_since_ && !low_by_volt ? *batt_low_voltage_since_ + low_timer : SimTime::max();
  const bool low_by_mah = params_.get(P::BATT_LOW_MAH) > 0.0 && left_mah < params_.get(P::BATT_LOW_MAH);
  const bool crit_by_mah = params_.get(P::BATT_CRT_MAH) > 0.0 && left_mah < params_.get(P::BATT_CRT_MAH);
  const double crt_volt = params_.get(P::BATT_CRT_VOLT);
  const bool crit_by_volt = crt_volt > 0.0 && voltage_v_ < crt_volt && low_by_volt;
  return {low_by_mah || low_by_volt, crit_by_mah || crit_by_volt};
}

void Vehicle::update_battery_failsafe() {
  using P = ParamId;
  // called only when its inputs (reading, parameters, flags) changed or its time window ended (update_failsafes):
  // else the answer is the last evaluation's, which acted already
  constexpr uint32_t kBatteryFlags = kFailsafeBatteryLow | kFailsafeBatteryCritical;
  battery_check_pending_ = false;
  battery_flags_seen_ = failsafe_flags_ & kBatteryFlags;  // a flag set below makes the next loop look again
  const BatteryState battery = battery_state();
  if (params_.get_int(P::BATT_MONITOR) == 0) return;
  // AP_BattMonitor::check_failsafes: WARNING "Battery %d is %s %.2fV used %.0f mAh"
  auto report = [&](const char* level) {
    send_text(Severity::Warning, std::string("Battery 1 is ") + level + " " + format_voltage(voltage_v_) +
                                     "V used " + std::to_string(std::lround(consumed_mah_)) + " mAh");
  };
  if (battery.critical && !(failsafe_flags_ & kFailsafeBatteryCritical)) {
    failsafe_flags_ |= kFailsafeBatteryCritical | kFailsafeBatteryLow;
    report("critical");
    failsafe_action(params_.get_int(P::BATT_FS_CRT_ACT), "BATTERY");
  } else if (battery.low && !(failsafe_flags_ & kFailsafeBatteryLow)) {
    failsafe_flags_ |= kFailsafeBatteryLow;
    report("low");
    failsafe_action(params_.get_int(P::BATT_FS_LOW_ACT), "BATTERY");
  }
}

void Vehicle::update_gcs_failsafe() {
  using P = ParamId;
  const int gcs_action = params_.get_int(P::FS_GCS_ENABLE);
  const bool gcs_lost = heartbeat_lost(gcs_action != 0, last_gcs_heartbeat_, now_,
                                       Duration::from_seconds(params_.get(P::FS_GCS_TIMEOUT)));
  if (gcs_lost && !(failsafe_flags_ & kFailsafeGcs)) {
    failsafe_flags_ |= kFailsafeGcs;
    send_text(Severity::Warning, "GCS Failsafe");
    const bool continue_manual = (params_.get_int(P::FS_OPTIONS) & 16) != 0 && mode_->has_manual_throttle();
    if (armed() && !continue_manual) failsafe_action(gcs_action == 5 ? 5 : (gcs_action == 7 ? 7 : 2), "GCS");
  } else if (!gcs_lost && (failsafe_flags_ & kFailsafeGcs)) {
    failsafe_flags_ &= ~kFailsafeGcs;
    send_text(Severity::Warning, "GCS Failsafe Cleared");
    state_changed_ = true;
  }
}

// As ArduCopter's failsafe_gcs_check / failsafe_gcs_on_event: nothing until a first HEARTBEAT was seen, one event
// when the silence exceeds the timeout (disarmed: only the message; landed: disarm; flying: LAND or RTL), cleared
// when HEARTBEATs return. FS_OPTIONS (a GCS setting) does not apply: a dead companion is not a pilot.
void Vehicle::update_companion_failsafe() {
  using Action = CompanionFailsafe::Action;
  const CompanionFailsafe& cfg = companion_failsafe_;
  const bool lost = heartbeat_lost(cfg.action != Action::Off, last_companion_heartbeat_, now_, cfg.timeout);
  if (lost && !(failsafe_flags_ & kFailsafeCompanion)) {
    failsafe_flags_ |= kFailsafeCompanion;
    send_text(Severity::Warning, "Companion Failsafe");
    failsafe_action(cfg.action == Action::Land ? 5 : 2, "COMPANION");  // FS_GCS_ENABLE numbering: 5 land, 2 RTL
  } else if (!lost && (failsafe_flags_ & kFailsafeCompanion)) {
    failsafe_flags_ &= ~kFailsafeCompanion;
    send_text(Severity::Warning, "Companion Failsafe Cleared");
    state_changed_ = true;
  }
}

void Vehicle::update_fence_failsafe() {
  // altitude ceiling and a cylinder around home, checked only while flying
  using P = ParamId;
  if (params_.get_int(P::FENCE_ENABLE) == 0 || !armed() || land_complete()) {
    failsafe_flags_ &= ~kFailsafeFence;
    return;
  }
  const int type = params_.get_int(P::FENCE_TYPE);
  const double dist = (state().position_ned_m.head<2>() - home_.ned_m.head<2>()).norm();
  const bool alt_breach = (type & 1) && alt_above_home_m() > params_.get(P::FENCE_ALT_MAX);
  const bool circle_breach = (type & 2) && dist > params_.get(P::FENCE_RADIUS);
  const uint32_t m = mode_number();
  const bool returning = m == static_cast<uint32_t>(ModeNumber::Rtl) || m == static_cast<uint32_t>(ModeNumber::Land);
  if ((alt_breach || circle_breach) && !(failsafe_flags_ & kFailsafeFence)) {
    failsafe_flags_ |= kFailsafeFence;
    send_text(Severity::Critical, circle_breach ? "Fence Breach: Circle" : "Fence Breach: Alt");
    const int action = params_.get_int(P::FENCE_ACTION);
    if (action != 0 && !returning) failsafe_action(action == 2 ? 5 : (action == 4 ? 7 : 2), "FENCE");
  } else if (!alt_breach && !circle_breach && (failsafe_flags_ & kFailsafeFence)) {
    // the breach clears once FENCE_MARGIN inside again
    const double margin = params_.get(P::FENCE_MARGIN);
    const bool well_inside = (!(type & 2) || dist < params_.get(P::FENCE_RADIUS) - margin) &&
                             (!(type & 1) || alt_above_home_m() < params_.get(P::FENCE_ALT_MAX) - margin);
    if (well_inside) {
      failsafe_flags_ &= ~kFailsafeFence;
      state_changed_ = true;
    }
  }
}

}  // namespace skyweave::autopilot
