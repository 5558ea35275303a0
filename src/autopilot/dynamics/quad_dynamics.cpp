#include "dynamics/quad_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxGyroRadS = 2000.0 * kPi / 180.0;

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// bit-for-bit equality (== would call -0 and 0 equal and NaN unequal to itself)
bool same_bits(const double* a, const double* b, size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }
bool same_bits(const QuadState& a, const QuadState& b) {
  return a.on_ground == b.on_ground && same_bits(a.position_ned_m.data(), b.position_ned_m.data(), 3) &&
         same_bits(a.velocity_ned_m_s.data(), b.velocity_ned_m_s.data(), 3) &&
         same_bits(a.accel_ned_m_s2.data(), b.accel_ned_m_s2.data(), 3) &&
         same_bits(a.attitude.coeffs().data(), b.attitude.coeffs().data(), 4) &&
         same_bits(a.gyro_body_rad_s.data(), b.gyro_body_rad_s.data(), 3) &&
         same_bits(a.motor_pwm.data(), b.motor_pwm.data(), 4) &&
         same_bits(a.motor_thrust_n.data(), b.motor_thrust_n.data(), 4);
}

}  // namespace

Vec3 euler_from_quaternion(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double pitch = std::asin(clamp(2.0 * (w * y - z * x), -1.0, 1.0));
  return {roll, pitch, yaw_from_quaternion(q)};
}

double yaw_from_quaternion(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

Eigen::Quaterniond quaternion_from_euler(double roll_rad, double pitch_rad, double yaw_rad) {
  const double cr = std::cos(roll_rad * 0.5), sr = std::sin(roll_rad * 0.5);
  const double cp = std::cos(pitch_rad * 0.5), sp = std::sin(pitch_rad * 0.5);
  const double cy = std::cos(yaw_rad * 0.5), sy = std::sin(yaw_rad * 0.5);
  return Eigen::Quaterniond(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                            cr * cp * sy - sr * sp * cy);
}

QuadDynamics::QuadDynamics(const QuadParams& params) : params_(params) {
  const double weight_n = params_.mass_kg * params_.gravity_m_s2;
  max_thrust_n_ = weight_n / (4.0 * params_.hover_thrust_fraction);
  // momentum theory: T = 0.5 rho A (v_out^2 - v_in^2) with T_max = 0.5 rho A v_max^2
  inflow_ref_m_s2_ = max_thrust_n_ / (params_.outflow_max_m_s * params_.outflow_max_m_s);
  // momentum drag k so that ref_speed at ref_angle is level unaccelerated flight (horizontal balance; the drag acts
  // on the body-x component v cos(a) and its earth-x part is cos(a) of that):
  // m g tan(a) = 0.5 rho CdA v^2 + k v cos(a)^2 sqrt(m g / cos(a))
  {
    const double a = params_.ref_angle_deg * kPi / 180.0, v = params_.ref_speed_m_s;
    const double body = 0.5 * params_.air_density_kg_m3 * params_.area_cd_m2 * v * v;
    // (thrust in that state is weight / cos(a); the inflow loss is made up by the motors)
    momentum_drag_ =
        std::max(0.0, (weight_n * std::tan(a) - body) / (v * std::cos(a) * std::cos(a) * std::sqrt(weight_n / std::cos(a))));
  }
  const double r = params_.diagonal_m * 0.5;
  const double ixx = 0.25 * params_.mass_kg * r * r;
  const double izz = 0.5 * params_.mass_kg * r * r;
  inertia_ = Eigen::Vector3d(ixx, ixx, izz).asDiagonal();
  inertia_inv_ = Vec3(1.0 / ixx, 1.0 / ixx, 1.0 / izz);
  angular_damping_per_s_ = (400.0 * kPi / 180.0) / (params_.ref_rot_rate_deg_s * kPi / 180.0);
  // "+" layout: M1 +90 deg CCW, M2 -90 deg CCW, M3 0 deg CW, M4 180 deg CW (angles from the nose, clockwise)
  const std::array<double, 4> angle_deg{90.0, -90.0, 0.0, 180.0};
  std::array<Vec3, 4> arm_body_m{};
  for (int i = 0; i < 4; ++i) {
    const double a = angle_deg[i] * kPi / 180.0;
    arm_body_m[i] = Vec3(r * std::cos(a), r * std::sin(a), 0.0);
  }
  // CCW props push the body clockwise (positive NED yaw)
  const std::array<double, 4> yaw_sign{1.0, 1.0, -1.0, -1.0};
  for (int i = 0; i < 4; ++i) {
    torque_per_n_[i] = Vec3(-arm_body_m[i].y(), arm_body_m[i].x(), yaw_sign[i] * params_.yaw_torque_per_n_m);
  }
  inv_pwm_span_ = 1.0 / (params_.pwm_thrust_max - params_.pwm_thrust_min);
  // translate()'s products of parameters, in the order it multiplied them (the same bits)
  max_accel_m_s2_ = 64.0 * params_.gravity_m_s2;
  drag_per_speed_ = -0.5 * params_.air_density_kg_m3 * params_.area_cd_m2;
  reset(Vec3::Zero(), 0.0);
}

void QuadDynamics::reset(const Vec3& position_ned_m, double yaw_rad) {
  state_ = QuadState{};
  state_.position_ned_m = position_ned_m;
  state_.attitude = quaternion_from_euler(0.0, 0.0, yaw_rad);
  state_.on_ground = position_ned_m.z() >= 0.0;
}

void QuadDynamics::step(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s) {
  last_step_was_rest_ = false;
  if (!state_.on_ground) {  // flying: never a fixed point, one flag test
    rest_.valid = false;
    integrate(cmd, dt_s, wind_ned_m_s);
    return;
  }
  const bool same_inputs = rest_.valid && same_bits(cmd.pwm.data(), rest_.cmd.pwm.data(), 4) &&
                           same_bits(&dt_s, &rest_.dt_s, 1) &&
                           same_bits(wind_ned_m_s.data(), rest_.wind_ned_m_s.data(), 3);
  if (same_inputs && same_bits(state_, rest_.state)) {
    last_step_was_rest_ = true;
    return;
  }
  const QuadState before = state_;
  integrate(cmd, dt_s, wind_ned_m_s);
  rest_.valid = same_bits(state_, before);
  if (rest_.valid) {
    rest_.state = state_;
    rest_.cmd = cmd;
    rest_.dt_s = dt_s;
    rest_.wind_ned_m_s = wind_ned_m_s;
  }
}

void QuadDynamics::integrate(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s) {
  QuadState& s = state_;
  // forces and torques of this step act at the attitude it starts with
  const Eigen::Matrix3d r_body_to_ned = s.attitude.toRotationMatrix();
  const Vec3 air_vel_ned = s.velocity_ned_m_s - wind_ned_m_s;
  const Vec3 air_vel_body = r_body_to_ned.transpose() * air_vel_ned;
  Vec3 torque_body = Vec3::Zero();
  const double total_thrust_n = run_motors(cmd, dt_s, -air_vel_body.z(), torque_body);
  rotate(torque_body, dt_s);
  translate(r_body_to_ned, air_vel_ned, air_vel_body, total_thrust_n, dt_s);
  apply_ground_contact();
}

double QuadDynamics::run_motors(const MotorCommands& cmd, double dt_s, double climb_in_m_s, Vec3& torque_body) {
  // motors: slew-limited command -> thrust with the expo curve, less the inflow loss when climbing
  // (climb_in_m_s: air entering the discs from above)
  QuadState& s = state_;
  const double max_change = params_.motor_slew_per_s * dt_s;
  const double inflow_loss = inflow_loss_n(climb_in_m_s);
  // thrust = max_thrust ((1 - e) c + e c^2) = c (linear + quadratic c), coefficients fixed by the parameters
  const double linear_n = max_thrust_n_ * (1.0 - params_.thrust_expo), quadratic_n = max_thrust_n_ * params_.thrust_expo;
  double total_thrust_n = 0.0;
  // summed in a local: through the reference the compiler stores and reloads it for every motor (it may alias s)
  Vec3 torque = torque_body;
  for (int i = 0; i < 4; ++i) {
    const double demand = clamp(cmd.pwm[i], 0.0, 1.0);
    s.motor_pwm[i] = clamp(demand, s.motor_pwm[i] - max_change, s.motor_pwm[i] + max_change);
    const double c = clamp((s.motor_pwm[i] - params_.pwm_thrust_min) * inv_pwm_span_, 0.0, 1.0);
    const double thrust = c > 0.0 ? std::max(c * (linear_n + quadratic_n * c) - inflow_loss, 0.0) : 0.0;
    s.motor_thrust_n[i] = thrust;
    total_thrust_n += thrust;
    // thrust acts along -z body at the arm: torque = r x (0, 0, -T), plus the rotor's reaction torque
    torque += torque_per_n_[i] * thrust;
  }
  torque_body = torque;
  return total_thrust_n;
}

void QuadDynamics::rotate(const Vec3& torque_body, double dt_s) {
  // rotational dynamics with SITL's angular damping
  QuadState& s = state_;
  const Vec3& w = s.gyro_body_rad_s;
  // the inertia is diagonal: a product with the diagonal is the matrix product without its nine-term sums
  const Vec3 gyroscopic = w.cross(inertia_.diagonal().cwiseProduct(w));
  Vec3 ang_accel = (torque_body - gyroscopic).cwiseProduct(inertia_inv_);
  ang_accel -= w * angular_damping_per_s_;
  s.gyro_body_rad_s += ang_accel * dt_s;
  for (int k = 0; k < 3; ++k) s.gyro_body_rad_s[k] = clamp(s.gyro_body_rad_s[k], -kMaxGyroRadS, kMaxGyroRadS);

  // attitude: q <- q * (1, w dt / 2), renormalised
  const Vec3 half = s.gyro_body_rad_s * (0.5 * dt_s);
  s.attitude = s.attitude * Eigen::Quaterniond(1.0, half.x(), half.y(), half.z());
  s.attitude.normalize();
}

void QuadDynamics::translate(const Eigen::Matrix3d& r_body_to_ned, const Vec3& air_vel_ned, const Vec3& air_vel_body,
                             double total_thrust_n, double dt_s) {
  // forces: thrust, momentum drag of the rotors (horizontal body), body drag in the air frame
  QuadState& s = state_;
  Vec3 force_body(0.0, 0.0, -total_thrust_n);
  const double mom = momentum_drag_ * std::sqrt(total_thrust_n);
  force_body.x() -= mom * air_vel_body.x();
  force_body.y() -= mom * air_vel_body.y();
  Vec3 accel_body = force_body / params_.mass_kg;
  for (int k = 0; k < 3; ++k) accel_body[k] = clamp(accel_body[k], -max_accel_m_s2_, max_accel_m_s2_);
  const Vec3 drag_ned = air_vel_ned * (drag_per_speed_ * air_vel_ned.norm());
  Vec3 accel_ned = r_body_to_ned * accel_body + drag_ned / params_.mass_kg;
  accel_ned.z() += params_.gravity_m_s2;

  s.velocity_ned_m_s += accel_ned * dt_s;
  s.position_ned_m += s.velocity_ned_m_s * dt_s;
  s.accel_ned_m_s2 = accel_ned;
}

void QuadDynamics::apply_ground_contact() {
  QuadState& s = state_;
  if (s.position_ned_m.z() < 0.0) {
    s.on_ground = false;
    return;
  }
  // resting on the ground: no sinking, no sliding, level, not rotating (SITL GROUND_BEHAVIOR_NO_MOVEMENT)
  s.on_ground = true;
  s.position_ned_m.z() = 0.0;
  s.velocity_ned_m_s = Vec3::Zero();
  s.accel_ned_m_s2 = Vec3::Zero();
  s.gyro_body_rad_s = Vec3::Zero();
  // the levelled attitude is a pure function of the attitude: the same bits in give the same bits out
  if (!same_bits(s.attitude.coeffs().data(), levelled_from_.coeffs().data(), 4)) {
    levelled_from_ = s.attitude;
    levelled_to_ = quaternion_from_euler(0.0, 0.0, yaw_from_quaternion(s.attitude));
  }
  s.attitude = levelled_to_;
}

double QuadDynamics::roll_rad() const { return euler_from_quaternion(state_.attitude).x(); }
double QuadDynamics::pitch_rad() const { return euler_from_quaternion(state_.attitude).y(); }
double QuadDynamics::yaw_rad() const { return yaw_from_quaternion(state_.attitude); }

}  // namespace skyweave::autopilot
