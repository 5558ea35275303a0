#pragma once
// Flight-mode interface (after ArduCopter's Mode class) and the helpers modes share: ground handling, landing
// control, position hold. One mode per file (mode_<name>.cpp); modes.hpp declares the concrete classes.
#include <cstdint>
#include <string>

#include "mode_numbers.hpp"
#include "modes/mode_table.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {

class Mode {
 public:
  explicit Mode(Vehicle& v) : v_(v) {}
  virtual ~Mode() = default;
  Mode(const Mode&) = delete;
  Mode& operator=(const Mode&) = delete;

  virtual ModeNumber number() const = 0;
  /// This mode's row in the mode table (name, MAV_STANDARD_MODE).
  const ModeInfo& info() const;
  const char* name() const { return info().name; }
  /// Prepares the mode; false (with `reason` for the STATUSTEXT) refuses the mode change.
  virtual bool init(bool ignore_checks, std::string& reason) = 0;
  /// One loop period: sets targets on the ControlStack (throttle, attitude, spool).
  virtual void run() = 0;
  virtual void exit() {}

  virtual bool allows_arming(ArmMethod) const { return false; }
  virtual bool requires_position() const { return true; }
  virtual bool has_manual_throttle() const { return false; }
  /// Sets MAV_MODE_FLAG_GUIDED_ENABLED in HEARTBEAT.base_mode (ArduCopter: the horizontal position modes).
  virtual bool guided_flag() const { return false; }
  /// MAV_CMD_NAV_TAKEOFF is possible in this mode (must_navigate: horizontal position is held by the autopilot).
  virtual bool has_user_takeoff(bool /*must_navigate*/) const { return false; }
  /// Starts a takeoff to `alt_m` above home; only called when has_user_takeoff().
  virtual bool do_user_takeoff_start(double /*alt_m*/) { return false; }
  virtual bool is_landing() const { return false; }
  virtual bool is_taking_off() const { return false; }
  /// Mode accepts SET_POSITION_TARGET_* (GUIDED, or AUTO running NAV_GUIDED_ENABLE).
  virtual bool in_guided_mode() const { return false; }

 protected:
  /// Disarmed or landed and idle: motors at ground idle (or off), controllers reset to the current state.
  void make_safe_ground_handling();
  /// ArduCopter land_run_vertical_control: LAND_SPEED below LAND_ALT_LOW, WPNAV_SPEED_DN (or LAND_SPEED_HIGH) above.
  void land_run_vertical_control();
  /// Holds the horizontal position target (or follows the pilot's repositioning) during landing.
  void land_run_horizontal_control();
  /// Landing: both of the above plus the attitude targets; disarms on touchdown when `disarm_on_land`.
  void land_run(bool disarm_on_land);
  /// Runs the position controllers and feeds the attitude controller with heading `yaw_rad`.
  void run_position_controllers(double yaw_rad, bool slew_yaw);
  /// Sets the speed limits the position modes use (WPNAV_*).
  void set_wpnav_limits();
  /// set_wpnav_limits() for every loop of a position mode (ArduCopter sets them each run): skipped while nothing it
  /// reads has changed since this mode last set them here: the parameters' generation (the vehicle applies a change
  /// to the tunables before the mode runs), the DO_CHANGE_SPEED overrides, and the controller's limits (nobody else
  /// set them since). Inline: one compare per input on the usual path (issue 12).
  void keep_wpnav_limits() {
    const SpeedOverrides& o = v_.speed_overrides();
    if (wpnav_kept_ && wpnav_kept_params_ == v_.params().generation() &&
        wpnav_kept_limits_ == stack().position.limits_generation() && o.xy_m_s == wpnav_kept_overrides_.xy_m_s &&
        o.up_m_s == wpnav_kept_overrides_.up_m_s && o.dn_m_s == wpnav_kept_overrides_.dn_m_s) {
      return;
    }
    set_wpnav_limits();
    wpnav_kept_ = true;
    wpnav_kept_params_ = v_.params().generation();
    wpnav_kept_limits_ = stack().position.limits_generation();
    wpnav_kept_overrides_ = o;
  }
  /// Current descent rate for landing at the current height (m/s, positive).
  double land_descent_rate() const;
  /// Pilot climb-rate demand from the throttle stick (10 % deadzone around mid), m/s up.
  double pilot_climb_rate() const;
  /// Pilot lean targets from the sticks (radians) and yaw rate (rad/s).
  void pilot_lean_and_yaw(double& roll, double& pitch, double& yaw_rate) const;
  /// Ground logic of the pilot-altitude modes (ALT_HOLD, LOITER): disarmed, landed, spooling and the throttle slew
  /// of a pilot or NAV_TAKEOFF lift-off. Returns true when the vehicle is flying and the mode should fly.
  bool manual_altitude_ground_logic(double climb_rate);
  /// Vertical control of the pilot-altitude modes: a NAV_TAKEOFF target first, then the pilot's climb rate.
  void manual_altitude_vertical(double climb_rate);
  /// NAV_TAKEOFF in a pilot-altitude mode: climb to this altitude above home after lift-off.
  bool start_user_takeoff(double alt_m);

  bool user_takeoff_active_ = false;
  double user_takeoff_alt_m_ = 0.0;
  // what keep_wpnav_limits() last set the limits from
  bool wpnav_kept_ = false;
  uint32_t wpnav_kept_params_ = 0, wpnav_kept_limits_ = 0;
  SpeedOverrides wpnav_kept_overrides_;

  Vehicle& v_;
  ControlStack& stack() { return v_.stack(); }
};

}  // namespace skyweave::autopilot
