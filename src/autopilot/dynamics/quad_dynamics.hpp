#pragma once
// Rigid-body quadcopter after ArduPilot SITL's multicopter model (SIM_Multicopter.cpp, SIM_Frame.cpp), frame "+".
// Frames: earth NED in metres relative to the vehicle's home (z = 0 is the ground), body FRD.
// Integration: explicit Euler (rates, then attitude, then velocity, then position), called at the physics rate.
// Pure library: no clock, no I/O; step() is a function of the state and the motor commands.
#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cpu_copy.hpp"
#include "skyweave/core/geo.hpp"

namespace skyweave::autopilot {

/// Airframe constants. Defaults are SITL's "+" quad (3 kg, 0.35 m diagonal, hover at 39 % thrust).
struct QuadParams {
  double mass_kg = 3.0;
  double diagonal_m = 0.35;
  /// Fraction of maximum thrust that holds the vehicle in hover (SITL hover_throttle / MOT_THST_HOVER).
  double hover_thrust_fraction = 0.39;
  /// Thrust curve: thrust fraction = (1 - e) c + e c^2 for normalised motor command c (MOT_THST_EXPO).
  double thrust_expo = 0.65;
  /// Normalised PWM (0 = 1000 us, 1 = 2000 us) where thrust starts and where it saturates (MOT_SPIN_MIN/MAX).
  double pwm_thrust_min = 0.15;
  double pwm_thrust_max = 0.95;
  /// Motor command slew limit, full range per second.
  double motor_slew_per_s = 150.0;
  double air_density_kg_m3 = 1.157;
  /// Body drag area x coefficient, applied to the air-relative velocity (F = -0.5 rho CdA |v| v).
  double area_cd_m2 = 0.174;
  /// SITL reference point: this speed is the steady state at this lean angle. The rotor momentum drag
  /// (horizontal body-frame force -k sqrt(total thrust) v_body) is calibrated from it together with area_cd_m2.
  double ref_speed_m_s = 15.08;
  double ref_angle_deg = 45.0;
  /// Rotor outflow speed at full thrust (SITL v_max); air entering the discs at v_in costs
  /// T_max (v_in / v_max)^2 of thrust per motor (momentum theory, SITL Motor).
  double outflow_max_m_s = 38.6;
  /// Rotor reaction torque per newton of thrust (SITL: 0.05 x diagonal).
  double yaw_torque_per_n_m = 0.05 * 0.35;
  /// Angular damping: terminal rotation rate (SITL refRotRate).
  double ref_rot_rate_deg_s = 120.0;
  double gravity_m_s2 = 9.80665;
};

/// Per-motor normalised PWM, 0 = 1000 us (stopped), 1 = 2000 us. Order: M1 right, M2 left, M3 front, M4 back ("+").
struct MotorCommands {
  std::array<double, 4> pwm{};
};

/// Complete dynamic state: copyable, hashable by value.
struct QuadState {
  Vec3 position_ned_m = Vec3::Zero();
  Vec3 velocity_ned_m_s = Vec3::Zero();
  /// Kinematic acceleration (dv/dt) of the last physics step, gravity included.
  Vec3 accel_ned_m_s2 = Vec3::Zero();
  /// Rotation body -> NED.
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  Vec3 gyro_body_rad_s = Vec3::Zero();
  /// Slew-limited normalised PWM actually applied to each motor.
  std::array<double, 4> motor_pwm{};
  std::array<double, 4> motor_thrust_n{};
  bool on_ground = true;
};

class QuadDynamics {
 public:
  explicit QuadDynamics(const QuadParams& params = {});

  /// Places the vehicle at rest on the ground (or at `position_ned_m`) with heading `yaw_rad`.
  void reset(const Vec3& position_ned_m, double yaw_rad);
  /// Advances the model by dt_s with the given motor commands. Wind is the air velocity in NED.
  void step(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s = Vec3::Zero());
  /// step()'s arithmetic in the build's baseline instructions (SSE2 on x86-64), without the resting shortcut: the
  /// reference step()'s AVX copy must match bit for bit (quad_dynamics_test.cpp).
  void step_plain(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s = Vec3::Zero());

  /// True when the last step() found the vehicle resting as the step before left it, with the same inputs, and
  /// skipped the arithmetic (its result is that state again).
  bool last_step_was_rest() const { return last_step_was_rest_; }
  const QuadState& state() const { return state_; }
  QuadState& mutable_state() { return state_; }
  const QuadParams& params() const { return params_; }

  /// Euler angles (ZYX) of the current attitude.
  double roll_rad() const;
  double pitch_rad() const;
  double yaw_rad() const;
  /// Maximum static thrust of one motor, newtons.
  double max_thrust_per_motor_n() const { return max_thrust_n_; }
  /// Thrust one motor loses to an inflow of v_in m/s (positive: air entering from above).
  double inflow_loss_n(double v_in_m_s) const { return inflow_ref_m_s2_ * v_in_m_s * std::fabs(v_in_m_s); }

 private:
  void step_on_ground(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s);
  // integrate() and its phases are defined inline in quad_dynamics.cpp, into step(): one body, no calls between them
  void integrate(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s);
  // integrate() in the copy this CPU runs: the AVX one where there is one and the CPU has AVX
  void integrate_on_this_cpu(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s);
#if defined(SKYWEAVE_AVX_COPY)
  // integrate() compiled for AVX, and for the build's baseline
  void integrate_avx(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s);
  void integrate_baseline(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s);
#endif
  // the phases of integrate(), in order
  double run_motors(const MotorCommands& cmd, double dt_s, double climb_in_m_s, Vec3& torque_body);
  // run_motors' per-motor part: slew-limits pwm towards the clamped commands, gives each motor's thrust, their body
  // torque and (returned) their total thrust
  double slew_and_thrust(const std::array<double, 4>& cmd_pwm, double max_change, double inflow_loss, double linear_n,
                         double quadratic_n, std::array<double, 4>& pwm, std::array<double, 4>& thrust,
                         Vec3& torque) const;
  void rotate(const Vec3& torque_body, double dt_s);
  void translate(const Eigen::Matrix3d& r_body_to_ned, const Vec3& air_vel_ned, const Vec3& air_vel_body,
                 double total_thrust_n, double dt_s);
  void apply_ground_contact();

  QuadParams params_;
  QuadState state_;
  double max_thrust_n_ = 0.0;       // per motor
  double inflow_ref_m_s2_ = 0.0;    // thrust lost per (m/s)^2 of inflow, per motor
  double momentum_drag_ = 0.0;      // k of the momentum drag
  Vec3 inertia_inv_ = Vec3::Ones();
  Vec3 inertia_difference_ = Vec3::Zero();  // (Izz - Iyy, Ixx - Izz, Iyy - Ixx): the gyroscopic term's factors
  double angular_damping_per_s_ = 0.0;  // SITL's 400 deg/s^2 per refRotRate, fixed by the parameters
  // body torque (N m) per newton of each motor's thrust, arm x (0, 0, -1) plus the yaw reaction: [axis][motor]
  std::array<std::array<double, 4>, 3> torque_per_n_{};
  double inv_pwm_span_ = 1.0;            // 1 / (pwm_thrust_max - pwm_thrust_min)
  double thrust_linear_n_ = 0.0, thrust_quadratic_n_ = 0.0;  // the thrust curve's coefficients, newtons
  double max_accel_m_s2_ = 0.0;          // 64 g: the body acceleration's clamp
  double inv_mass_kg_ = 1.0;
  double momentum_drag_per_kg_ = 0.0;    // momentum_drag_ / mass
  double drag_per_speed_per_kg_ = 0.0;   // -0.5 rho CdA / mass: body drag acceleration per (m/s)^2 of air speed
  // apply_ground_contact's last levelling, input -> output: at rest with the motors off the attitude it levels is the
  // same loop after loop, and levelling costs two atan2, an asin and three sincos
  Eigen::Quaterniond levelled_from_{NAN, NAN, NAN, NAN}, levelled_to_ = Eigen::Quaterniond::Identity();
  // a step on the ground that left the state bit for bit as it found it, and its inputs: step() is a pure function of
  // state and inputs, so the same state with the same inputs again is that state again (a vehicle waiting on the
  // ground, motors stopped or at a steady idle, costs a compare instead of the physics)
  struct Rest {
    bool valid = false;
    QuadState state;
    MotorCommands cmd;
    double dt_s = 0.0;
    Vec3 wind_ned_m_s = Vec3::Zero();
  } rest_;
  bool last_step_was_rest_ = false;
};

/// Euler angles (roll, pitch, yaw; ZYX convention) of a body -> NED rotation.
Vec3 euler_from_quaternion(const Eigen::Quaterniond& q);
/// The yaw of euler_from_quaternion alone, with the same bits (one atan2 instead of two atan2 and an asin).
double yaw_from_quaternion(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternion_from_euler(double roll_rad, double pitch_rad, double yaw_rad);

}  // namespace skyweave::autopilot
