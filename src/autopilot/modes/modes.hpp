#pragma once
// The concrete flight modes. Each is implemented in its own mode_<name>.cpp; the mode table (modes.cpp, declared
// in mode_table.hpp) names them and builds them, in mode-number order.
#include <memory>
#include <vector>

#include "modes/circle_path.hpp"
#include "modes/mode.hpp"
#include "modes/mode_table.hpp"
#include "modes/takeoff.hpp"

namespace skyweave::autopilot {

/// Manual: pilot sticks -> lean angles and yaw rate, pilot throttle with the hover-centred curve.
class ModeStabilize : public Mode {
 public:
  using Mode::Mode;
  ModeNumber number() const override { return ModeNumber::Stabilize; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool allows_arming(ArmMethod) const override { return true; }
  bool requires_position() const override { return false; }
  bool has_manual_throttle() const override { return true; }
};

/// GUIDED: takeoff, position / velocity targets from MAVLink, hold otherwise.
class ModeGuided : public Mode {
 public:
  enum class SubMode { TakeOff, Pos, VelAccel, PosVelAccel };
  using Mode::Mode;
  ModeNumber number() const override { return ModeNumber::Guided; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool allows_arming(ArmMethod m) const override { return m == ArmMethod::Mavlink; }
  bool guided_flag() const override { return true; }
  bool has_user_takeoff(bool) const override { return true; }
  bool do_user_takeoff_start(double alt_m) override;
  bool is_taking_off() const override { return submode_ == SubMode::TakeOff && !takeoff_.complete(); }
  bool in_guided_mode() const override { return true; }

  /// Position target: NE metres from the start point and altitude above home (m). Never times out.
  bool set_destination(const Vec2& ne_m, double alt_above_home_m, bool use_yaw, double yaw_rad);
  /// Velocity target (NED m/s) with optional position; times out after GUID_TIMEOUT.
  void set_velocity(const Vec3& vel_ned_m_s, bool use_yaw, double yaw_rad, bool use_yaw_rate, double yaw_rate_rad_s);
  /// Position + velocity target (NED).
  void set_destination_posvel(const Vec3& pos_ned_m, const Vec3& vel_ned_m_s, bool use_yaw, double yaw_rad);
  /// Hold at the current stopping point.
  void stop();
  /// CONDITION_YAW: face this heading.
  void set_yaw(double yaw_rad) {
    use_yaw_ = true;
    yaw_target_rad_ = yaw_rad;
  }
  /// DO_PAUSE_CONTINUE: hold position, then return to the previous target.
  bool pause();
  bool resume();
  SubMode submode() const { return submode_; }
  /// Target in NED metres from the start point (position submodes).
  const Vec3& target_ned_m() const { return target_ned_m_; }
  /// True once per arrival at a position target (for MISSION_ITEM_REACHED(0)).
  bool take_arrival();

 private:
  bool taking_off_on_ground() const { return submode_ == SubMode::TakeOff && !takeoff_.complete() && v_.land_complete(); }
  void takeoff_run();
  void pos_run();
  void vel_run();
  void posvel_run();
  double auto_yaw(bool moving);

  SubMode submode_ = SubMode::Pos;
  AutoTakeoff takeoff_;
  Vec3 target_ned_m_ = Vec3::Zero();
  Vec3 target_vel_ned_m_s_ = Vec3::Zero();
  SimTime last_target_time_;
  bool use_yaw_ = false;
  double yaw_target_rad_ = 0.0;
  bool use_yaw_rate_ = false;
  double yaw_rate_rad_s_ = 0.0;
  bool arrived_ = false;
  bool arrival_pending_ = false;
  bool paused_ = false;
  SubMode paused_submode_ = SubMode::Pos;
  Vec3 paused_target_ned_m_ = Vec3::Zero();
};

/// LAND: descend at LAND_SPEED (faster above LAND_ALT_LOW), hold position, disarm on touchdown.
class ModeLand : public Mode {
 public:
  using Mode::Mode;
  ModeNumber number() const override { return ModeNumber::Land; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool is_landing() const override { return true; }
};

/// ALT_HOLD: pilot lean and yaw rate, the autopilot holds altitude; throttle stick commands a climb rate.
class ModeAltHold : public Mode {
 public:
  using Mode::Mode;
  ModeNumber number() const override { return ModeNumber::AltHold; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool allows_arming(ArmMethod) const override { return true; }
  bool requires_position() const override { return false; }
  bool has_user_takeoff(bool must_navigate) const override { return !must_navigate; }
  bool do_user_takeoff_start(double alt_m) override { return start_user_takeoff(alt_m); }
  bool is_taking_off() const override { return user_takeoff_active_; }
};

/// The pilot-flown position-hold modes (LOITER, POSHOLD): armable, GPS-held, NAV_TAKEOFF as in ALT_HOLD.
class PilotPositionMode : public Mode {
 public:
  using Mode::Mode;
  bool allows_arming(ArmMethod) const override { return true; }
  bool guided_flag() const override { return true; }
  bool has_user_takeoff(bool) const override { return true; }
  bool do_user_takeoff_start(double alt_m) override { return start_user_takeoff(alt_m); }
  bool is_taking_off() const override { return user_takeoff_active_; }
};

/// LOITER: position and altitude hold; sticks command horizontal speed (LOIT_SPEED) and climb rate.
class ModeLoiter : public PilotPositionMode {
 public:
  using PilotPositionMode::PilotPositionMode;
  ModeNumber number() const override { return ModeNumber::Loiter; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
};

/// POSHOLD: pilot lean angles while the sticks are out, then brake against the motion, then hold position.
class ModePosHold : public PilotPositionMode {
 public:
  using PilotPositionMode::PilotPositionMode;
  ModeNumber number() const override { return ModeNumber::PosHold; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;

 private:
  enum class Phase { Pilot, Brake, Hold };
  void update_phase();
  void slew_brake_lean();
  /// Brakes for one period; false once braking is over (the phase is then Hold).
  bool run_brake(double yaw_rate);
  Phase phase_ = Phase::Hold;
  SimTime brake_since_;
  double brake_roll_rad_ = 0.0, brake_pitch_rad_ = 0.0;
};

/// CIRCLE: circle a point CIRCLE_RADIUS ahead at CIRCLE_RATE, nose to the centre, holding altitude.
class ModeCircle : public Mode {
 public:
  using Mode::Mode;
  ModeNumber number() const override { return ModeNumber::Circle; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool guided_flag() const override { return true; }
  const CirclePath& path() const { return path_; }

 private:
  double max_angular_rate_rad_s() const;
  CirclePath path_;
  double angular_rate_rad_s_ = 0.0;
  double hold_alt_m_ = 0.0;
};

/// BRAKE: stop as fast as possible (7.5 m/s^2) and hold position and altitude.
class ModeBrake : public Mode {
 public:
  using Mode::Mode;
  ModeNumber number() const override { return ModeNumber::Brake; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool guided_flag() const override { return true; }
};

/// RTL: climb to RTL_ALT (cone-limited near home), return, loiter RTL_LOIT_TIME, land (or hold RTL_ALT_FINAL).
class ModeRtl : public Mode {
 public:
  enum class State { Climb, Return, Loiter, FinalDescent, Land };
  using Mode::Mode;
  ModeNumber number() const override { return ModeNumber::Rtl; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool guided_flag() const override { return true; }
  bool is_landing() const override { return state_ == State::Land; }
  State state() const { return state_; }
  double return_alt_m() const { return return_alt_m_; }

 private:
  bool target_reached(const Vec2& ne, double up_m) const;
  void set_rtl_limits();
  State state_ = State::Climb;
  double return_alt_m_ = 15.0;  // above home
  Vec2 climb_ne_m_ = Vec2::Zero();
  SimTime loiter_start_;
  double yaw_hold_rad_ = 0.0;
};

/// AUTO: runs the stored mission (NAV_TAKEOFF, NAV_WAYPOINT, NAV_LAND, NAV_RETURN_TO_LAUNCH, NAV_LOITER_TIME,
/// NAV_LOITER_UNLIM, NAV_LOITER_TURNS, DO_CHANGE_SPEED, DO_JUMP) with ArduCopter's feedback and mission-end rules.
/// One handler row per MAV_CMD (mode_auto.cpp) says how an item starts and runs.
class ModeAuto : public Mode {
 public:
  enum class Step { Idle, Takeoff, Waypoint, Land, Rtl, LoiterTime, LoiterUnlim, LoiterTurns, Done };
  explicit ModeAuto(Vehicle& v) : Mode(v), rtl_(v) {}
  ModeNumber number() const override { return ModeNumber::Auto; }
  bool init(bool ignore_checks, std::string& reason) override;
  void run() override;
  bool allows_arming(ArmMethod) const override { return (v_.params().get_int(ParamId::AUTO_OPTIONS) & 1) != 0; }
  bool guided_flag() const override { return true; }
  bool is_landing() const override { return step_ == Step::Land || (step_ == Step::Rtl && rtl_.is_landing()); }
  bool is_taking_off() const override { return step_ == Step::Takeoff && !takeoff_.complete(); }
  /// Restarts the mission at item `seq` (MISSION_SET_CURRENT / DO_SET_MISSION_CURRENT).
  bool set_current(uint16_t seq);
  /// Pause holds position; resume continues the current item (DO_PAUSE_CONTINUE).
  bool pause();
  bool resume();
  Step step() const { return step_; }

 private:
  struct ItemHandler;
  static const ItemHandler* find_handler(uint16_t command);
  void enter(Step step, const ItemHandler* handler);
  void resume_or_restart_mission();
  // starting items: DO items run at once, then the next NAV item starts
  void start_item(uint16_t seq);
  uint16_t run_do_items(uint16_t seq);
  void start_nav_item(const MissionItem& it);
  uint16_t do_jump(uint16_t seq, const MissionItem& it);
  uint16_t do_change_speed(uint16_t seq, const MissionItem& it);
  void start_takeoff(const MissionItem& it);
  void start_waypoint(const MissionItem& it);
  void start_loiter_time(const MissionItem& it);
  void start_loiter_unlim(const MissionItem& it);
  void start_loiter_turns(const MissionItem& it);
  void start_land(const MissionItem& it);
  void start_rtl(const MissionItem& it);
  void advance();
  void item_complete();
  Vec3 item_target_ned(const MissionItem& it, bool& has_latlon) const;
  // one loop period of the active NAV item
  bool ready_to_fly();
  bool run_landed();
  void run_takeoff();
  bool waypoint_passes_through() const;
  void run_waypoint();
  void run_loiter_time();
  void run_loiter_unlim();
  void run_loiter_turns();
  void run_land();
  void run_rtl();
  bool fly_to(const Vec3& target_ned, double radius_m, bool stop_at_target);
  void hold_position();

  ModeRtl rtl_;
  AutoTakeoff takeoff_;
  Step step_ = Step::Idle;
  const ItemHandler* active_ = nullptr;  // the running NAV item's handler; nullptr when Idle or Done
  uint32_t mission_generation_ = ~0u;
  Vec3 target_ned_m_ = Vec3::Zero();
  bool reached_ = false;
  SimTime reached_at_;
  double hold_s_ = 0.0;
  double yaw_rad_ = 0.0;
  bool paused_ = false;
  bool land_moving_ = false;  // NAV_LAND with a location: fly there first
  // NAV_LOITER_TURNS
  CirclePath circle_;
  double circle_total_rad_ = 0.0;
};

/// Builds every implemented mode for `v`.
std::vector<std::unique_ptr<Mode>> make_modes(Vehicle& v);

}  // namespace skyweave::autopilot
