#include "power/rotor_power.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace skyweave::autopilot {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxNewtonSteps = 30;  // a bound only: from hover to 30 m/s edgewise it settles within 8
}  // namespace

double induced_velocity_m_s(double thrust_n, double axial_m_s, double edgewise_m_s, double disc_area_m2,
                            double air_density_kg_m3) {
  if (!(thrust_n > 0.0)) return 0.0;
  const double vh2 = thrust_n / (2.0 * air_density_kg_m3 * disc_area_m2);  // hover induced velocity squared
  // a descent is priced as hover: momentum theory has no solution in the vortex-ring state, and descending a
  // multicopter at 1-2 m/s costs about what hovering does
  const double ax = std::max(axial_m_s, 0.0);
  // Glauert's v_i = v_h^2 / sqrt(edgewise^2 + (axial + v_i)^2) is the root of g(v) = v s(v) - v_h^2 with
  // s(v) = sqrt(edgewise^2 + (axial + v)^2). g is increasing and convex for v >= 0 and g(v_h) >= 0, so Newton's
  // method from v_h falls monotonically onto the root: about five steps where a damped fixed-point iteration took
  // up to 30 (a fifth of a swarm run's instructions, issue 12). It stops when a step no longer lowers v, so the result
  // is the same on every machine.
  double vi = std::sqrt(vh2);
  for (int k = 0; k < kMaxNewtonSteps; ++k) {
    const double w = ax + vi;
    const double s2 = edgewise_m_s * edgewise_m_s + w * w;
    const double s = std::sqrt(s2);
    const double next = vi - (vi * s2 - vh2 * s) / (s2 + vi * w);  // v - g / g', both multiplied by s
    if (std::isnan(next)) return next;
    if (!(next < vi)) break;
    vi = next;
  }
  return vi;
}

RotorPowerModel::RotorPowerModel(const RotorPowerParams& params)
    : params_(params), disc_area_m2_(kPi * 0.25 * params.rotor_diameter_m * params.rotor_diameter_m) {}

double RotorPowerModel::rotor_shaft_power_w(double thrust_n, double axial_m_s, double edgewise_m_s) const {
  if (!(thrust_n > 0.0)) return 0.0;
  const double rho = params_.air_density_kg_m3;
  const double vi = induced_velocity_m_s(thrust_n, axial_m_s, edgewise_m_s, disc_area_m2_, rho);
  // ideal power: induced plus the work against the axial flow (climb, the drag a tilted disc overcomes)
  const double ideal_w = thrust_n * (vi + axial_m_s);
  // profile and non-ideal losses, sized by the figure of merit in hover (P_hover = T v_h / FM) and kept at that
  // thrust's hover value: they depend on the rotor speed, not on the inflow
  const double hover_ideal_w = thrust_n * std::sqrt(thrust_n / (2.0 * rho * disc_area_m2_));
  const double profile_w = hover_ideal_w * (1.0 / params_.figure_of_merit - 1.0);
  // in descent the air gives some power back, never more than half of what hovering costs
  return std::max(ideal_w + profile_w, 0.5 * (hover_ideal_w + profile_w));
}

#if defined(__SSE2__)
void RotorPowerModel::shaft_powers_w(const std::array<double, 4>& thrust_n, double axial_m_s, double edgewise_m_s,
                                     std::array<double, 4>& shaft_w) const {
  // rotor_shaft_power_w (with induced_velocity_m_s) for two rotors per instruction, each line the scalar one's
  // operation, so every rotor's result has the scalar bits (power_test.cpp compares them): the Newton steps run until
  // both lanes have stopped, a stopped lane keeping its value
  const double rho = params_.air_density_kg_m3;
  const __m128d zero = _mm_setzero_pd(), half = _mm_set1_pd(0.5);
  const __m128d disc = _mm_set1_pd(2.0 * rho * disc_area_m2_);
  const __m128d profile_per_w = _mm_set1_pd(1.0 / params_.figure_of_merit - 1.0);
  const __m128d ax = _mm_set1_pd(std::max(axial_m_s, 0.0)), axial = _mm_set1_pd(axial_m_s);
  const __m128d edge2 = _mm_set1_pd(edgewise_m_s * edgewise_m_s);
  for (int i = 0; i < 4; i += 2) {
    const __m128d t = _mm_loadu_pd(&thrust_n[i]);
    const __m128d positive = _mm_cmpgt_pd(t, zero);
    const __m128d vh2 = _mm_div_pd(t, disc);
    const __m128d vh = _mm_sqrt_pd(vh2);
    __m128d vi = vh, active = positive;
    for (int k = 0; k < kMaxNewtonSteps && _mm_movemask_pd(active) != 0; ++k) {
      const __m128d w = _mm_add_pd(ax, vi);
      const __m128d s2 = _mm_add_pd(edge2, _mm_mul_pd(w, w));
      const __m128d s = _mm_sqrt_pd(s2);
      const __m128d next = _mm_sub_pd(vi, _mm_div_pd(_mm_sub_pd(_mm_mul_pd(vi, s2), _mm_mul_pd(vh2, s)),
                                                     _mm_add_pd(s2, _mm_mul_pd(vi, w))));
      const __m128d lower = _mm_cmplt_pd(next, vi);
      const __m128d take = _mm_and_pd(active, _mm_or_pd(lower, _mm_cmpunord_pd(next, next)));  // a NaN is returned
      vi = _mm_or_pd(_mm_and_pd(take, next), _mm_andnot_pd(take, vi));
      active = _mm_and_pd(active, lower);
    }
    const __m128d ideal = _mm_mul_pd(t, _mm_add_pd(vi, axial));
    const __m128d hover_ideal = _mm_mul_pd(t, vh);
    const __m128d profile = _mm_mul_pd(hover_ideal, profile_per_w);
    // std::max(a, b) is (a < b ? b : a), _mm_max_pd(b, a)
    const __m128d power = _mm_max_pd(_mm_mul_pd(half, _mm_add_pd(hover_ideal, profile)), _mm_add_pd(ideal, profile));
    _mm_storeu_pd(&shaft_w[i], _mm_and_pd(positive, power));
  }
}
#endif

double RotorPowerModel::electrical_power_w(const QuadState& state) const {
  // the air in the body frame (FRD): the discs' axis is body z, air from above is a body velocity of -z
  const Vec3 v_body = state.attitude.conjugate() * state.velocity_ned_m_s;
  const double axial_m_s = -v_body.z();
  const double edgewise_m_s = v_body.head<2>().norm();
  std::array<double, 4> rotor_w{};
#if defined(__SSE2__)
  shaft_powers_w(state.motor_thrust_n, axial_m_s, edgewise_m_s, rotor_w);
#else
  for (size_t i = 0; i < 4; ++i) rotor_w[i] = rotor_shaft_power_w(state.motor_thrust_n[i], axial_m_s, edgewise_m_s);
#endif
  double shaft_w = 0.0;
  for (double w : rotor_w) shaft_w += w;
  return shaft_w / params_.drive_efficiency + params_.avionics_w;
}

}  // namespace skyweave::autopilot
