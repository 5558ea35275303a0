#pragma once
// Motor output stage after ArduPilot AP_MotorsMatrix ("+" frame): spool state machine (MOT_SPOOL_TIME), mixing of
// roll/pitch/yaw/throttle thrust demands with attitude priority, and thrust linearisation (MOT_THST_EXPO,
// MOT_SPIN_ARM/MIN/MAX) to normalised PWM. Pure: time is the dt passed to output().
#include <array>

#include "cpu_copy.hpp"
#include "dynamics/quad_dynamics.hpp"

namespace skyweave::autopilot {

enum class SpoolState { ShutDown, GroundIdle, SpoolingUp, ThrottleUnlimited, SpoolingDown };
enum class DesiredSpool { ShutDown, GroundIdle, ThrottleUnlimited };

struct MotorsParams {
  double spin_arm = 0.10;
  double spin_min = 0.15;
  double spin_max = 0.95;
  double thrust_expo = 0.65;
  double spool_time_s = 0.5;
  double thrust_hover = 0.39;  // MOT_THST_HOVER: thrust fraction at hover
};

/// Saturation flags of the last output(), consumed by the controllers (anti-windup) and the land detector.
struct MotorLimits {
  bool roll_pitch = false;
  bool yaw = false;
  bool throttle_lower = false;
  bool throttle_upper = false;
};

class Motors {
 public:
  explicit Motors(const MotorsParams& params = {}) : params_(params) {}

  void set_armed(bool armed);
  bool armed() const { return armed_; }
  /// Motor interlock (AP_Motors::set_interlock): without it the motors stay shut down even when armed. ArduCopter
  /// withholds it for ARMING_DELAY_SEC after arming (Vehicle does the same).
  void set_interlock(bool on) { interlock_ = on; }
  bool interlock() const { return interlock_; }
  void set_desired_spool(DesiredSpool d) { desired_ = d; }
  DesiredSpool desired_spool() const { return desired_; }
  SpoolState spool_state() const { return state_; }

  /// Demands for the next output(): roll/pitch/yaw in normalised thrust (-1..1), throttle as thrust fraction 0..1.
  void set_roll_pitch_yaw(double roll, double pitch, double yaw) { roll_ = roll; pitch_ = pitch; yaw_ = yaw; }
  void set_throttle(double throttle) { throttle_in_ = throttle; }
  double throttle_in() const { return throttle_in_; }
  /// Throttle actually applied by the last output() (thrust fraction, after spool limits).
  double throttle_out() const { return throttle_out_; }

  /// Runs the spool state machine for dt_s and produces the PWM commands.
  MotorCommands output(double dt_s) {
    update_spool(dt_s);
    return output_commands();
  }
  /// output() in its two halves: the spool state machine for dt_s (it reads the throttle demand, not roll/pitch/yaw),
  /// then the PWM commands for the spool state it left.
  void update_spool(double dt_s);
  // from a copy compiled for AVX on CPUs that have it (cpu_copy.hpp: the same source and bits, fewer instructions),
  // picked here so that the caller calls it directly
  MotorCommands output_commands() { SKYWEAVE_CALL_CPU_COPY(output_commands_avx, output_commands_plain); }
  /// output_commands() in the build's baseline instructions (SSE2 on x86-64): the reference its AVX copy must match
  /// bit for bit (motors_test.cpp).
  MotorCommands output_commands_plain();
  /// Stopped or idling (ShutDown, GroundIdle): output_commands() does not use the roll/pitch/yaw demands.
  bool demands_ignored() const { return state_ == SpoolState::ShutDown || state_ == SpoolState::GroundIdle; }
  const MotorLimits& limits() const { return limits_; }
  MotorsParams& params() { return params_; }
  const MotorsParams& params() const { return params_; }

  /// Normalised motor command c (0..1) that produces thrust fraction t with the expo curve.
  double thrust_to_command(double thrust_fraction) const;

 private:
  // four motor values as two SSE2 lane pairs (control/lanes.hpp): motors 1 and 2, motors 3 and 4
  using V2 = double __attribute__((vector_size(16)));
  struct Lanes {
    V2 m01, m23;
  };
  // output_commands()'s arithmetic, defined inline in the .cpp into each copy: for the build's baseline and for AVX
  MotorCommands output_commands_body();
#if defined(SKYWEAVE_AVX_COPY)
  MotorCommands output_commands_avx();
#endif
  Lanes mix();
  // the mixer's stages, in order; each sets its saturation flags in limits_
  double limit_throttle();
  Lanes mix_roll_pitch();
  double limit_yaw(const Lanes& rp, double throttle);
  Lanes fit_outputs(const Lanes& rp, double yaw, double throttle);

  MotorsParams params_;
  bool armed_ = false;
  bool interlock_ = true;
  DesiredSpool desired_ = DesiredSpool::ShutDown;
  SpoolState state_ = SpoolState::ShutDown;
  double spin_up_ratio_ = 0.0;      // 0..1 of MOT_SPIN_MIN (ground idle is MOT_SPIN_ARM / MOT_SPIN_MIN of it)
  double throttle_thrust_max_ = 0.0;  // 0..1 authority while spooling
  double roll_ = 0.0, pitch_ = 0.0, yaw_ = 0.0;
  double throttle_in_ = 0.0;
  double throttle_out_ = 0.0;
  MotorLimits limits_;
};

}  // namespace skyweave::autopilot
