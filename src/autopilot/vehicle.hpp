#pragma once
// The flight controller without its MAVLink shell: physics + controllers (ControlStack), flight modes, arming,
// land detection, battery monitor, home, failsafes. The shell (copter.cpp) turns MAVLink into calls on this class
// and turns its state into telemetry; modes read and drive it through the accessors below.
// Frames: NED metres relative to the vehicle's start point (CopterConfig::home); altitudes above home are "up".
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/control_stack.hpp"
#include "land_detector.hpp"
#include "mission.hpp"
#include "mode_numbers.hpp"
#include "params.hpp"
#include "power/barometer.hpp"
#include "power/battery.hpp"
#include "power/rotor_power.hpp"
#include "skyweave/autopilot/copter.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/core/time.hpp"
#include "vehicle_notices.hpp"

namespace skyweave::autopilot {

class Mode;

enum class ArmMethod { Mavlink, Rc, Mission };
enum class ModeReason { Gcs, Rc, Failsafe, MissionEnd, Fence, Command, Landed };

/// STATUSTEXT severities (MAV_SEVERITY).
enum class Severity : uint8_t { Emergency = 0, Alert = 1, Critical = 2, Error = 3, Warning = 4, Notice = 5, Info = 6, Debug = 7 };

struct StatusText {
  Severity severity;
  std::string text;
};

/// SI values derived from the parameter table; refreshed only when a parameter changes.
struct Tunables {
  double wp_speed_m_s = 10.0, wp_speed_up_m_s = 2.5, wp_speed_dn_m_s = 1.5;
  double wp_accel_m_s2 = 2.5, wp_accel_z_m_s2 = 1.0, wp_radius_m = 2.0;
  double loit_speed_m_s = 12.5, loit_accel_m_s2 = 5.0, loit_brk_accel_m_s2 = 2.5;
  double land_speed_m_s = 0.5, land_speed_high_m_s = 0.0, land_alt_low_m = 10.0;
  double pilot_speed_up_m_s = 2.5, pilot_speed_dn_m_s = 2.5, pilot_accel_z_m_s2 = 2.5;
  double angle_max_rad = 0.5235987755982988;
  double disarm_delay_s = 10.0;
  double tkoff_slew_time_s = 2.0, tkoff_thr_max = 0.9;
  double guid_timeout_s = 3.0;
  double rtl_alt_m = 15.0, rtl_alt_final_m = 0.0, rtl_climb_min_m = 0.0, rtl_speed_m_s = 0.0, rtl_cone_slope = 3.0;
  double rtl_loit_time_s = 5.0;
  double hover_throttle = 0.39;
};

/// Latest pilot stick input (RC_CHANNELS_OVERRIDE / MANUAL_CONTROL), normalised.
struct PilotInput {
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  // -1..1
  double throttle = 0.0;                      // 0..1
  bool valid = false;
  SimTime updated;
};

struct Home {
  GeoPoint geo;
  Vec3 ned_m = Vec3::Zero();  // relative to the vehicle's start point
  bool set = false;
};

class Vehicle {
 public:
  explicit Vehicle(const CopterConfig& config);
  ~Vehicle();
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;

  /// One loop period: failsafes, mode, control, physics, land detector, auto-disarm. `now` is the end of the period.
  void update(SimTime now) {
    update_clock(now);
    run_loop();
  }
  /// update() for a caller that has already moved the clock to the end of the period (update_clock): the shell
  /// does before it handles the step's frames, and the loop need not do it again.
  void run_loop();
  /// Moves the clock to `now` before the shell handles this step's frames (commands are stamped with it).
  void update_clock(SimTime now) {
    if (!started_) {
      boot_ = now;
      started_ = true;
    }
    now_ = now;
  }

  // --- arming and modes (all send ArduCopter's STATUSTEXTs themselves) ---
  bool arm(ArmMethod method, bool force);
  /// Disarms; `reason` is the event detail.
  void disarm(const std::string& reason);
  /// Switches mode if the target mode accepts; else keeps the current one and says why.
  bool set_mode(uint32_t number, ModeReason reason);
  Mode& mode() { return *mode_; }
  const Mode& mode() const { return *mode_; }
  /// The mode with this number (HEARTBEAT.custom_mode), or nullptr; looked up in the mode table.
  Mode* find_mode(uint32_t number);
  /// Every mode this vehicle has, in mode-table order (mode-number order, AVAILABLE_MODES).
  const std::vector<std::unique_ptr<Mode>>& modes() const { return modes_; }
  uint32_t mode_number() const;
  const char* current_mode_name() const;

  // --- state ---
  SimTime now() const { return now_; }
  SimTime boot_time() const { return boot_; }
  uint32_t time_boot_ms() const { return static_cast<uint32_t>((now_ - boot_).count_ns() / 1000000); }
  double dt() const { return dt_s_; }
  bool armed() const { return stack_.motors.armed(); }
  bool land_complete() const { return land_.land_complete(); }
  bool land_complete_maybe() const { return land_.land_complete_maybe(); }
  void set_land_complete(bool v);
  bool auto_armed() const { return auto_armed_; }
  void set_auto_armed(bool v) { auto_armed_ = v; }
  bool airborne() const { return airborne_; }
  /// The simulated EKF has a position estimate (CopterConfig::ekf_warmup_s has passed since boot).
  bool position_estimate_ok() const { return started_ && (now_ - boot_).count_ns() >= ekf_warmup_ns_; }
  uint8_t sysid() const { return sysid_; }

  Params& params() { return params_; }
  const Params& params() const { return params_; }
  const Tunables& tun() const { return tun_; }
  ControlStack& stack() { return stack_; }
  const ControlStack& stack() const { return stack_; }
  const QuadState& state() const { return stack_.state(); }
  PilotInput& pilot() { return pilot_; }
  const PilotInput& pilot() const { return pilot_; }
  Mission& mission() { return mission_; }
  const Mission& mission() const { return mission_; }
  /// DO_CHANGE_SPEED: a positive speed for one axis (cleared on disarm).
  void set_speed_override(SpeedAxis axis, double speed_m_s) { speed_overrides_.set(axis, speed_m_s); }
  const SpeedOverrides& speed_overrides() const { return speed_overrides_; }
  /// Notices for the shell (vehicle_notices.hpp), drained once per step.
  void note_item_reached(uint16_t seq) { notices_.reached_items.push_back(seq); }
  void note_mission_current_changed() { notices_.mission_current_changed = true; }
  void note_home_changed() { notices_.home_changed = true; }
  VehicleNotices take_notices() { return std::exchange(notices_, VehicleNotices{}); }
  bool has_notices() const {
    return !notices_.reached_items.empty() || notices_.mission_current_changed || notices_.home_changed;
  }

  // --- position helpers ---
  const LocalFrame& frame() const { return frame_; }
  const Home& home() const { return home_; }
  /// Sets home to a position (NED relative to the start point); false if it is unreasonably far (> 50 km).
  bool set_home(const GeoPoint& geo);
  void set_home_to_current();
  /// Altitude above home, metres.
  double alt_above_home_m() const { return -state().position_ned_m.z() + home_.ned_m.z(); }
  /// Converts a geodetic point to NED relative to the start point.
  Vec3 to_ned(const GeoPoint& p) const { return frame_.to_ned(p); }
  GeoPoint to_geo(const Vec3& ned) const { return frame_.to_geo(ned); }
  /// Euler angles (roll, pitch, yaw) of the attitude at the end of the last loop. Worked out (two atan2, an asin)
  /// on first use after a loop: telemetry asks at its stream rates, the flight controllers use heading().
  const Vec3& euler() const {
    if (euler_stale_) {
      euler_ = euler_from_quaternion(stack_.state().attitude);  // only the loop moves the attitude
      euler_stale_ = false;
    }
    return euler_;
  }
  double yaw_rad() const { return euler().z(); }
  /// Cosine and sine of the current yaw, computed once per loop with the Euler angles.
  const Heading& heading() const { return heading_; }

  // --- outputs for the shell ---
  void send_text(Severity severity, std::string text);
  std::vector<StatusText>& texts() { return texts_; }
  std::vector<FlightEvent>& events() { return events_; }
  void record_event(std::string kind, std::string detail);
  /// True once after a mode or arming change (the shell sends an extra HEARTBEAT).
  bool take_state_changed() { const bool c = state_changed_; state_changed_ = false; return c; }
  /// Total battery current (A), voltage (V), consumed charge (mAh) and remaining (%; -1 unknown).
  double current_a() const { return current_a_; }
  double voltage_v() const { return voltage_v_; }
  double consumed_mah() const { return battery_.consumed_mah(); }
  /// Electrical energy drawn from the battery since boot, joules.
  double energy_j() const { return battery_.energy_j(); }
  int battery_remaining_pct() const;
  /// The barometer's latest reading: absolute pressure (Pa) and temperature (deg C).
  double pressure_pa() const { return baro_.pressure_pa(); }
  double baro_temperature_c() const { return baro_.temperature_c(); }
  static constexpr uint32_t kFailsafeBatteryLow = 1, kFailsafeBatteryCritical = 2, kFailsafeGcs = 4, kFailsafeFence = 8,
                            kFailsafeCompanion = 16;
  /// A HEARTBEAT from the ground station (SYSID_MYGCS) arrived now.
  void gcs_heartbeat() {
    last_gcs_heartbeat_ = now_;
    recheck_failsafes();
  }
  /// A HEARTBEAT from this vehicle's onboard computer (the agent) arrived now.
  void companion_heartbeat() {
    last_companion_heartbeat_ = now_;
    recheck_failsafes();
  }
  /// Bit set of active failsafes (Failsafe enum bits); HEARTBEAT reports CRITICAL while any is set.
  uint32_t failsafe_flags() const { return failsafe_flags_; }
  bool any_failsafe() const { return failsafe_flags_ != 0; }
  void set_failsafe_flag(uint32_t bit, bool on) {
    failsafe_flags_ = on ? (failsafe_flags_ | bit) : (failsafe_flags_ & ~bit);
    recheck_failsafes();
  }
  /// Throttle mix is at minimum (used by the land detector): a descent is being demanded or the pilot is at zero.
  bool throttle_mix_min() const;

 private:
  void refresh_tunables();
  void update_land_detector();
  void update_motor_interlock();
  void update_auto_disarm();
  void update_sensors();
  void battery_due();
  void read_battery();
  void update_flight_events();
  // failsafe.cpp
  struct BatteryState {
    bool low = false;
    bool critical = false;
  };
  void update_failsafes();
  /// One of update_failsafes' inputs changed (a heartbeat, a parameter, a battery reading, a flag): the next loop
  /// runs it.
  void recheck_failsafes() { failsafe_check_due_ = kCheckNow; }
  SimTime next_failsafe_change() const;
  BatteryState battery_state();
  void update_battery_failsafe();
  void update_gcs_failsafe();
  void update_fence_failsafe();
  void update_companion_failsafe();
  void failsafe_action(int action, const char* what);

  uint8_t sysid_;
  LocalFrame frame_;
  Params params_;
  uint32_t params_generation_ = ~0u;
  Tunables tun_;
  // the per-loop checks' parameters in the units they compare, refreshed with the tunables (refresh_tunables)
  struct LoopParams {
    bool gcs_enabled = false;        // FS_GCS_ENABLE != 0
    Duration gcs_timeout;            // FS_GCS_TIMEOUT
    bool fence_enabled = false;      // FENCE_ENABLE != 0
    Duration disarm_delay;           // DISARM_DELAY
  } loop_params_;
  ControlStack stack_;
  LandDetector land_;
  PilotInput pilot_;
  Mission mission_;
  Home home_;
  std::vector<std::unique_ptr<Mode>> modes_;
  Mode* mode_ = nullptr;
  SimTime now_, boot_;
  bool started_ = false;
  double dt_s_;
  int64_t ekf_warmup_ns_ = 0;
  bool auto_armed_ = false;
  bool airborne_ = false;
  bool state_changed_ = false;
  SimTime auto_disarm_begin_;
  SimTime interlock_at_ = SimTime::max();  // the end of the arming delay (motor interlock withheld); max disarmed
  mutable Vec3 euler_ = Vec3::Zero();
  mutable bool euler_stale_ = false;
  Heading heading_;
  uint32_t failsafe_flags_ = 0;
  // update_failsafes acts only when a check's condition differs from its flag. Between input changes (which call
  // recheck_failsafes) the conditions change only at known times (a heartbeat timeout or the battery's low-voltage
  // timer running out), or every loop while the position-dependent fence is on: the loop runs it from this time on
  static constexpr SimTime kCheckNow = SimTime::from_ns(INT64_MIN);
  SimTime failsafe_check_due_ = kCheckNow;
  std::optional<SimTime> last_gcs_heartbeat_;
  CompanionFailsafe companion_failsafe_;
  std::optional<SimTime> last_companion_heartbeat_;
  std::optional<SimTime> batt_low_voltage_since_;
  // update_battery_failsafe's answer changes only with its inputs (a battery read, a parameter, its own flags) or when
  // the BATT_LOW_TIMER of a low voltage runs out: it re-evaluates then, and the other loops keep the last answer
  bool battery_check_pending_ = true;
  uint32_t battery_flags_seen_ = 0;  // its flags (failsafe_flags_ battery bits) when it last evaluated
  SimTime battery_check_due_ = SimTime::max();
  double current_a_ = 0.0, voltage_v_ = 0.0, consumed_mah_ = 0.0;
  RotorPowerModel power_;
  Battery battery_;
  // the battery monitor's read period in whole loops (kBatteryReadHz), the loops since its last read and the count
  // at which it reads next (1 before the first read: the first loop reads)
  int battery_period_loops_ = 1;
  int battery_loops_pending_ = 0;
  int battery_read_after_loops_ = 1;
  bool battery_empty_ = false;  // the pack was empty at the last read
  // update_sensors calls battery_due when this counts down to 0, after sensor_countdown_loops_ loops: at the next
  // read, or every loop once the pack is empty
  int sensor_countdown_ = 1;
  int sensor_countdown_loops_ = 1;
  Barometer baro_;
  double start_alt_amsl_m_;
  std::vector<StatusText> texts_;
  std::vector<FlightEvent> events_;
  SpeedOverrides speed_overrides_;
  VehicleNotices notices_;
};

}  // namespace skyweave::autopilot
