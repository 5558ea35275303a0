#include "power/rotor_power.hpp"

#include <algorithm>
#include <cmath>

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

double RotorPowerModel::electrical_power_w(const QuadState& state) const {
  // the air in the body frame (FRD): the discs' axis is body z, air from above is a body velocity of -z
  const Vec3 v_body = state.attitude.conjugate() * state.velocity_ned_m_s;
  const double axial_m_s = -v_body.z();
  const double edgewise_m_s = v_body.head<2>().norm();
  double shaft_w = 0.0;
  for (double thrust_n : state.motor_thrust_n) shaft_w += rotor_shaft_power_w(thrust_n, axial_m_s, edgewise_m_s);
  return shaft_w / params_.drive_efficiency + params_.avionics_w;
}

}  // namespace skyweave::autopilot
