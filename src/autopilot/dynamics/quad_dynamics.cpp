#include "dynamics/quad_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxGyroRadS = 2000.0 * kPi / 180.0;

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// bit-for-bit equality (== would call -0 and 0 equal and NaN unequal to itself)
bool same_bits(const double* a, const double* b, size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }
#if defined(__SSE2__)
// clamp() of two lanes at once with clamp()'s NaN and -0 behaviour: std::max(v, lo) is (v < lo ? lo : v), which is
// _mm_max_pd(lo, v), and std::min(v, hi) is (hi < v ? hi : v), _mm_min_pd(hi, v). Scalar, the compiler turns the
// std::max / std::min into compares and branches (issue 12)
__m128d clamp2(__m128d v, __m128d lo, __m128d hi) { return _mm_min_pd(hi, _mm_max_pd(lo, v)); }
#endif

// clamp() of each element, bit for bit
void clamp3(Vec3& v, double lo, double hi) {
#if defined(__SSE2__)
  const __m128d l = _mm_set1_pd(lo), h = _mm_set1_pd(hi);
  _mm_storeu_pd(v.data(), clamp2(_mm_loadu_pd(v.data()), l, h));
  _mm_store_sd(v.data() + 2, _mm_min_sd(h, _mm_max_sd(l, _mm_load_sd(v.data() + 2))));
#else
  for (int k = 0; k < 3; ++k) v[k] = clamp(v[k], lo, hi);
#endif
}

bool same_bits(const QuadState& a, const QuadState& b) {
  // the motors first: on the ground they are what changes from step to step while the rest stays levelled and still,
  // so an unequal pair is found after two comparisons instead of seven
  return a.on_ground == b.on_ground && same_bits(a.motor_pwm.data(), b.motor_pwm.data(), 4) &&
         same_bits(a.motor_thrust_n.data(), b.motor_thrust_n.data(), 4) &&
         same_bits(a.position_ned_m.data(), b.position_ned_m.data(), 3) &&
         same_bits(a.velocity_ned_m_s.data(), b.velocity_ned_m_s.data(), 3) &&
         same_bits(a.accel_ned_m_s2.data(), b.accel_ned_m_s2.data(), 3) &&
         same_bits(a.attitude.coeffs().data(), b.attitude.coeffs().data(), 4) &&
         same_bits(a.gyro_body_rad_s.data(), b.gyro_body_rad_s.data(), 3);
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
  inertia_inv_ = Vec3(1.0 / ixx, 1.0 / ixx, 1.0 / izz);
  inertia_difference_ = Vec3(izz - ixx, ixx - izz, ixx - ixx);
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
    torque_per_n_[0][i] = -arm_body_m[i].y();
    torque_per_n_[1][i] = arm_body_m[i].x();
    torque_per_n_[2][i] = yaw_sign[i] * params_.yaw_torque_per_n_m;
  }
  inv_pwm_span_ = 1.0 / (params_.pwm_thrust_max - params_.pwm_thrust_min);
  // thrust = max_thrust ((1 - e) c + e c^2) = c (linear + quadratic c)
  thrust_linear_n_ = max_thrust_n_ * (1.0 - params_.thrust_expo);
  thrust_quadratic_n_ = max_thrust_n_ * params_.thrust_expo;
  // translate()'s products of parameters
  max_accel_m_s2_ = 64.0 * params_.gravity_m_s2;
  inv_mass_kg_ = 1.0 / params_.mass_kg;
  momentum_drag_per_kg_ = momentum_drag_ * inv_mass_kg_;
  drag_per_speed_per_kg_ = -0.5 * params_.air_density_kg_m3 * params_.area_cd_m2 * inv_mass_kg_;
  reset(Vec3::Zero(), 0.0);
}

void QuadDynamics::reset(const Vec3& position_ned_m, double yaw_rad) {
  state_ = QuadState{};
  state_.position_ned_m = position_ned_m;
  state_.attitude = quaternion_from_euler(0.0, 0.0, yaw_rad);
  state_.on_ground = position_ned_m.z() >= 0.0;
}

[[gnu::always_inline]] inline void QuadDynamics::integrate_on_this_cpu(const MotorCommands& cmd, double dt_s,
                                                                        const Vec3& wind_ned_m_s) {
#if defined(SKYWEAVE_AVX_COPY)
  if (kCpuHasAvx) {
    integrate_avx(cmd, dt_s, wind_ned_m_s);
    return;
  }
  integrate_baseline(cmd, dt_s, wind_ned_m_s);
#else
  integrate(cmd, dt_s, wind_ned_m_s);
#endif
}

void QuadDynamics::step(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s) {
  last_step_was_rest_ = false;
  if (!state_.on_ground) {  // flying: never a fixed point, one flag test
    rest_.valid = false;
    integrate_on_this_cpu(cmd, dt_s, wind_ned_m_s);
    return;
  }
  step_on_ground(cmd, dt_s, wind_ned_m_s);
}

void QuadDynamics::step_plain(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s) {
  last_step_was_rest_ = false;
  rest_.valid = false;
  integrate(cmd, dt_s, wind_ned_m_s);
}

// out of line: its copy of the state would otherwise cost every flying step a stack frame (issue 12)
[[gnu::noinline]] void QuadDynamics::step_on_ground(const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s) {
  const bool same_inputs = rest_.valid && same_bits(cmd.pwm.data(), rest_.cmd.pwm.data(), 4) &&
                           same_bits(&dt_s, &rest_.dt_s, 1) &&
                           same_bits(wind_ned_m_s.data(), rest_.wind_ned_m_s.data(), 3);
  if (same_inputs && same_bits(state_, rest_.state)) {
    last_step_was_rest_ = true;
    return;
  }
  const QuadState before = state_;
  integrate_on_this_cpu(cmd, dt_s, wind_ned_m_s);
  rest_.valid = same_bits(state_, before);
  if (rest_.valid) {
    rest_.state = state_;
    rest_.cmd = cmd;
    rest_.dt_s = dt_s;
    rest_.wind_ned_m_s = wind_ned_m_s;
  }
}

[[gnu::always_inline]] inline void QuadDynamics::integrate(const MotorCommands& cmd, double dt_s,
                                                            const Vec3& wind_ned_m_s) {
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

[[gnu::always_inline]] inline double QuadDynamics::slew_and_thrust(const std::array<double, 4>& cmd_pwm, double max_change,
                                                                   double inflow_loss,
                                     double linear_n, double quadratic_n, std::array<double, 4>& pwm,
                                     std::array<double, 4>& thrust, Vec3& torque) const {
  const double pwm_min = params_.pwm_thrust_min, span = inv_pwm_span_;
#if defined(__SSE2__)
  // two motors per instruction (the loop below costs ~40 instructions a motor, issue 12): each line is the scalar one's
  // operation with the same operand order, so NaN and -0 come out bit for bit as they do from the loop
  // (quad_dynamics_test.cpp compares the two)
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), change = _mm_set1_pd(max_change);
  const __m128d v_min = _mm_set1_pd(pwm_min), v_span = _mm_set1_pd(span), loss = _mm_set1_pd(inflow_loss);
  const __m128d lin = _mm_set1_pd(linear_n), quad = _mm_set1_pd(quadratic_n);
  __m128d lanes[2];  // the thrust of motors 1 and 2, 3 and 4
  for (int i = 0; i < 4; i += 2) {
    const __m128d demand = clamp2(_mm_loadu_pd(&cmd_pwm[i]), zero, one);
    const __m128d was = _mm_loadu_pd(&pwm[i]);
    const __m128d now = clamp2(demand, _mm_sub_pd(was, change), _mm_add_pd(was, change));
    _mm_storeu_pd(&pwm[i], now);
    const __m128d c = clamp2(_mm_mul_pd(_mm_sub_pd(now, v_min), v_span), zero, one);
    const __m128d lifted = _mm_max_pd(zero, _mm_sub_pd(_mm_mul_pd(c, _mm_add_pd(lin, _mm_mul_pd(quad, c))), loss));
    lanes[i / 2] = _mm_and_pd(_mm_cmpgt_pd(c, zero), lifted);
    _mm_storeu_pd(&thrust[i], lanes[i / 2]);
  }
  // sums in the fallback's order: (motor 1 + motor 3) + (motor 2 + motor 4)
  const auto moment = [&](const std::array<double, 4>& per_n) {
    return _mm_add_pd(_mm_mul_pd(lanes[0], _mm_loadu_pd(&per_n[0])), _mm_mul_pd(lanes[1], _mm_loadu_pd(&per_n[2])));
  };
  const __m128d x = moment(torque_per_n_[0]), y = moment(torque_per_n_[1]), z = moment(torque_per_n_[2]);
  const __m128d total = _mm_add_pd(lanes[0], lanes[1]);
  const __m128d xy = _mm_add_pd(_mm_unpacklo_pd(x, y), _mm_unpackhi_pd(x, y));
  const __m128d z_total = _mm_add_pd(_mm_unpacklo_pd(z, total), _mm_unpackhi_pd(z, total));
  _mm_storeu_pd(torque.data(), xy);
  _mm_store_sd(torque.data() + 2, z_total);
  return _mm_cvtsd_f64(_mm_unpackhi_pd(z_total, z_total));
#else
  for (int i = 0; i < 4; ++i) {
    const double demand = clamp(cmd_pwm[i], 0.0, 1.0);
    pwm[i] = clamp(demand, pwm[i] - max_change, pwm[i] + max_change);
    const double c = clamp((pwm[i] - pwm_min) * span, 0.0, 1.0);
    thrust[i] = c > 0.0 ? std::max(c * (linear_n + quadratic_n * c) - inflow_loss, 0.0) : 0.0;
  }
  for (int k = 0; k < 3; ++k) {
    const std::array<double, 4>& per_n = torque_per_n_[k];
    torque[k] = (per_n[0] * thrust[0] + per_n[2] * thrust[2]) + (per_n[1] * thrust[1] + per_n[3] * thrust[3]);
  }
  return (thrust[0] + thrust[2]) + (thrust[1] + thrust[3]);
#endif
}

[[gnu::always_inline]] inline double QuadDynamics::run_motors(const MotorCommands& cmd, double dt_s, double climb_in_m_s,
                                                              Vec3& torque_body) {
  // motors: slew-limited command -> thrust with the expo curve, less the inflow loss when climbing
  // (climb_in_m_s: air entering the discs from above)
  QuadState& s = state_;
  const double max_change = params_.motor_slew_per_s * dt_s;
  const double inflow_loss = inflow_loss_n(climb_in_m_s);
  // thrust acts along -z body at the arm: torque = r x (0, 0, -T), plus the rotor's reaction torque
  return slew_and_thrust(cmd.pwm, max_change, inflow_loss, thrust_linear_n_, thrust_quadratic_n_, s.motor_pwm,
                         s.motor_thrust_n, torque_body);
}

[[gnu::always_inline]] inline void QuadDynamics::rotate(const Vec3& torque_body, double dt_s) {
  // rotational dynamics with SITL's angular damping
  QuadState& s = state_;
  const Vec3& w = s.gyro_body_rad_s;
  // w x (I w) for the diagonal inertia: (wy wz (Izz - Iyy), wz wx (Ixx - Izz), wx wy (Iyy - Ixx)), the differences
  // fixed by the parameters (the z term is 0 with Ixx = Iyy)
  const Vec3 gyroscopic = Vec3(w.y() * w.z(), w.z() * w.x(), w.x() * w.y()).cwiseProduct(inertia_difference_);
  Vec3 ang_accel = (torque_body - gyroscopic).cwiseProduct(inertia_inv_);
  ang_accel -= w * angular_damping_per_s_;
  s.gyro_body_rad_s += ang_accel * dt_s;
  clamp3(s.gyro_body_rad_s, -kMaxGyroRadS, kMaxGyroRadS);

  // attitude: q <- q * (1, w dt / 2), renormalised to first order: q (3 - |q|^2) / 2 is q / |q| to within
  // (|q|^2 - 1)^2 and |q|^2 - 1 is |w dt / 2|^2 (1e-5 at 400 Hz and 2.5 rad/s), so the norm stays 1 to ~1e-10 and each
  // step pulls it back (SITL normalises its quaternion every step, SIM_Aircraft.cpp); no square root, no division
  const Vec3 half = s.gyro_body_rad_s * (0.5 * dt_s);
  s.attitude = s.attitude * Eigen::Quaterniond(1.0, half.x(), half.y(), half.z());
  s.attitude.coeffs() *= 1.5 - 0.5 * s.attitude.squaredNorm();
}

[[gnu::always_inline]] inline void QuadDynamics::translate(const Eigen::Matrix3d& r_body_to_ned, const Vec3& air_vel_ned,
                                                            const Vec3& air_vel_body,
                             double total_thrust_n, double dt_s) {
  // forces: thrust, momentum drag of the rotors (horizontal body), body drag in the air frame
  QuadState& s = state_;
  // (forces divided by the mass: accelerations, with the mass's reciprocal folded into the constants)
  const double mom_per_kg = momentum_drag_per_kg_ * std::sqrt(total_thrust_n);
  Vec3 accel_body(-mom_per_kg * air_vel_body.x(), -mom_per_kg * air_vel_body.y(), -total_thrust_n * inv_mass_kg_);
  clamp3(accel_body, -max_accel_m_s2_, max_accel_m_s2_);
  const Vec3 drag_ned = air_vel_ned * (drag_per_speed_per_kg_ * air_vel_ned.norm());
  Vec3 accel_ned = r_body_to_ned * accel_body + drag_ned;
  accel_ned.z() += params_.gravity_m_s2;

  s.velocity_ned_m_s += accel_ned * dt_s;
  s.position_ned_m += s.velocity_ned_m_s * dt_s;
  s.accel_ned_m_s2 = accel_ned;
}

[[gnu::always_inline]] inline void QuadDynamics::apply_ground_contact() {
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

#if defined(SKYWEAVE_AVX_COPY)
// The two copies out of line, so that step() is a flag test and a jump to one of them (cpu_copy.hpp: the AVX copy is
// the same source in three-operand instructions, a quarter fewer of them; the same bits, a NaN's sign aside,
// quad_dynamics_test.cpp)
[[SKYWEAVE_AVX_COPY_ATTRIBUTES]] void QuadDynamics::integrate_avx(
    const MotorCommands& cmd, double dt_s, const Vec3& wind_ned_m_s) {
  integrate(cmd, dt_s, wind_ned_m_s);
}
[[gnu::noinline]] void QuadDynamics::integrate_baseline(const MotorCommands& cmd, double dt_s,
                                                        const Vec3& wind_ned_m_s) {
  integrate(cmd, dt_s, wind_ned_m_s);
}
#endif

double QuadDynamics::roll_rad() const { return euler_from_quaternion(state_.attitude).x(); }
double QuadDynamics::pitch_rad() const { return euler_from_quaternion(state_.attitude).y(); }
double QuadDynamics::yaw_rad() const { return yaw_from_quaternion(state_.attitude); }

}  // namespace skyweave::autopilot
