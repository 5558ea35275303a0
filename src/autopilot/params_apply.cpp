#include "params_apply.hpp"

#include <algorithm>

#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kCdegToRad = 3.14159265358979323846 / 18000.0;
using P = ParamId;

/// The SI cache the modes read (ArduPilot's cm, cm/s, cdeg and ms parameters in metres, m/s, rad, s).
void apply_tunables(const Params& p, Tunables& t) {
  t.wp_speed_m_s = std::max(p.get(P::WPNAV_SPEED), 20.0) / 100.0;
  t.wp_speed_up_m_s = std::max(p.get(P::WPNAV_SPEED_UP), 10.0) / 100.0;
  t.wp_speed_dn_m_s = std::max(p.get(P::WPNAV_SPEED_DN), 10.0) / 100.0;
  t.wp_accel_m_s2 = std::max(p.get(P::WPNAV_ACCEL), 50.0) / 100.0;
  t.wp_accel_z_m_s2 = std::max(p.get(P::WPNAV_ACCEL_Z), 50.0) / 100.0;
  t.wp_radius_m = std::max(p.get(P::WPNAV_RADIUS), 5.0) / 100.0;
  t.loit_speed_m_s = std::max(p.get(P::LOIT_SPEED), 20.0) / 100.0;
  t.loit_accel_m_s2 = std::max(p.get(P::LOIT_ACC_MAX), 100.0) / 100.0;
  t.loit_brk_accel_m_s2 = std::max(p.get(P::LOIT_BRK_ACCEL), 25.0) / 100.0;
  t.land_speed_m_s = std::max(std::abs(p.get(P::LAND_SPEED)), 30.0) / 100.0;
  t.land_speed_high_m_s = std::max(p.get(P::LAND_SPEED_HIGH), 0.0) / 100.0;
  t.land_alt_low_m = std::max(p.get(P::LAND_ALT_LOW), 100.0) / 100.0;
  t.pilot_speed_up_m_s = std::max(p.get(P::PILOT_SPEED_UP), 50.0) / 100.0;
  // PILOT_SPEED_DN 0 means "same as up"
  t.pilot_speed_dn_m_s = p.get(P::PILOT_SPEED_DN) > 0.0 ? p.get(P::PILOT_SPEED_DN) / 100.0 : t.pilot_speed_up_m_s;
  t.pilot_accel_z_m_s2 = std::max(p.get(P::PILOT_ACCEL_Z), 50.0) / 100.0;
  t.angle_max_rad = std::clamp(p.get(P::ANGLE_MAX), 1000.0, 8000.0) * kCdegToRad;
  t.disarm_delay_s = std::clamp(p.get(P::DISARM_DELAY), 0.0, 127.0);
  t.tkoff_slew_time_s = std::clamp(p.get(P::TKOFF_SLEW_TIME), 0.25, 5.0);
  t.tkoff_thr_max = std::clamp(p.get(P::TKOFF_THR_MAX), 0.0, 1.0);
  t.guid_timeout_s = std::max(p.get(P::GUID_TIMEOUT), 0.1);
  t.rtl_alt_m = std::max(p.get(P::RTL_ALT), 0.0) / 100.0;
  t.rtl_alt_final_m = std::max(p.get(P::RTL_ALT_FINAL), 0.0) / 100.0;
  t.rtl_climb_min_m = std::max(p.get(P::RTL_CLIMB_MIN), 0.0) / 100.0;
  t.rtl_speed_m_s = std::max(p.get(P::RTL_SPEED), 0.0) / 100.0;
  t.rtl_cone_slope = p.get(P::RTL_CONE_SLOPE);
  t.rtl_loit_time_s = std::max(p.get(P::RTL_LOIT_TIME), 0.0) / 1000.0;
  t.hover_throttle = std::clamp(p.get(P::MOT_THST_HOVER), 0.1, 0.8);
}

void apply_motors(const Params& p, const Tunables& t, Motors& motors) {
  MotorsParams& m = motors.params();
  m.spin_arm = std::clamp(p.get(P::MOT_SPIN_ARM), 0.0, 0.5);
  m.spin_min = std::clamp(p.get(P::MOT_SPIN_MIN), 0.0, 0.5);
  m.spin_max = std::clamp(p.get(P::MOT_SPIN_MAX), m.spin_min + 0.1, 1.0);
  m.spool_time_s = std::clamp(p.get(P::MOT_SPOOL_TIME), 0.05, 2.0);
  m.thrust_expo = std::clamp(p.get(P::MOT_THST_EXPO), -1.0, 1.0);
  m.thrust_hover = t.hover_throttle;
}

void apply_attitude(const Params& p, const Tunables& t, AttitudeController& attitude) {
  AttitudeParams& a = attitude.mutable_params();
  a.angle_p_roll = p.get(P::ATC_ANG_RLL_P);
  a.angle_p_pitch = p.get(P::ATC_ANG_PIT_P);
  a.angle_p_yaw = p.get(P::ATC_ANG_YAW_P);
  a.input_tc_s = std::clamp(p.get(P::ATC_INPUT_TC), 0.0, 1.0);
  a.accel_roll_max_rad_s2 = std::max(p.get(P::ATC_ACCEL_R_MAX), 1000.0) * kCdegToRad;
  a.accel_pitch_max_rad_s2 = std::max(p.get(P::ATC_ACCEL_P_MAX), 1000.0) * kCdegToRad;
  a.accel_yaw_max_rad_s2 = std::max(p.get(P::ATC_ACCEL_Y_MAX), 1000.0) * kCdegToRad;
  a.slew_yaw_rad_s = std::max(p.get(P::ATC_SLEW_YAW), 500.0) * kCdegToRad;
  a.angle_max_rad = t.angle_max_rad;
  attitude.set_rate_gains(
      PidGains{p.get(P::ATC_RAT_RLL_P), p.get(P::ATC_RAT_RLL_I), p.get(P::ATC_RAT_RLL_D), 0.0,
               p.get(P::ATC_RAT_RLL_IMAX), 0.0, p.get(P::ATC_RAT_RLL_FLTD)},
      PidGains{p.get(P::ATC_RAT_PIT_P), p.get(P::ATC_RAT_PIT_I), p.get(P::ATC_RAT_PIT_D), 0.0,
               p.get(P::ATC_RAT_PIT_IMAX), 0.0, p.get(P::ATC_RAT_PIT_FLTD)},
      PidGains{p.get(P::ATC_RAT_YAW_P), p.get(P::ATC_RAT_YAW_I), p.get(P::ATC_RAT_YAW_D), 0.0,
               p.get(P::ATC_RAT_YAW_IMAX), p.get(P::ATC_RAT_YAW_FLTE), 0.0});
}

void apply_position(const Params& p, const Tunables& t, PositionController& position) {
  // ArduPilot's z acceleration gains act on cm/s^2 and output throttle per mille
  PositionParams& ps = position.mutable_params();
  ps.pos_xy_p = p.get(P::PSC_POSXY_P);
  ps.vel_xy = PidGains{p.get(P::PSC_VELXY_P), p.get(P::PSC_VELXY_I), p.get(P::PSC_VELXY_D), 0.0,
                       p.get(P::PSC_VELXY_IMAX) / 100.0, p.get(P::PSC_VELXY_FLTE), p.get(P::PSC_VELXY_FLTD)};
  ps.pos_z_p = p.get(P::PSC_POSZ_P);
  ps.vel_z = PidGains{p.get(P::PSC_VELZ_P), p.get(P::PSC_VELZ_I), 0.0, 0.0, p.get(P::PSC_VELZ_IMAX) / 100.0,
                      p.get(P::PSC_VELZ_FLTE), 0.0};
  ps.accel_z = PidGains{p.get(P::PSC_ACCZ_P) * 0.1, p.get(P::PSC_ACCZ_I) * 0.1, p.get(P::PSC_ACCZ_D) * 0.1, 0.0,
                        p.get(P::PSC_ACCZ_IMAX) / 1000.0, p.get(P::PSC_ACCZ_FLTE), 0.0};
  ps.jerk_xy_m_s3 = std::max(p.get(P::PSC_JERK_XY), 0.5);
  ps.jerk_z_m_s3 = std::max(p.get(P::PSC_JERK_Z), 0.5);
  ps.angle_max_rad = t.angle_max_rad;
  position.apply_gains();
}

}  // namespace

void apply_params(const Params& p, ControlStack& stack, Tunables& t) {
  // the tunables first: the controllers take the hover throttle and ANGLE_MAX from them
  apply_tunables(p, t);
  apply_motors(p, t, stack.motors);
  apply_attitude(p, t, stack.attitude);
  apply_position(p, t, stack.position);
}

}  // namespace skyweave::autopilot
