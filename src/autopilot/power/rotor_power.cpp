#include "power/rotor_power.hpp"

#include <algorithm>
#include <cmath>

namespace skyweave::autopilot {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kInflowIterations = 30;  // damped fixed point: converges to < 1e-6 m/s from hover to 30 m/s
}  // namespace

double induced_velocity_m_s(double thrust_n, double axial_m_s, double edgewise_m_s, double disc_area_m2,
                            double air_density_kg_m3) {
  if (!(thrust_n > 0.0)) return 0.0;
  const double vh2 = thrust_n / (2.0 * air_density_kg_m3 * disc_area_m2);  // hover induced velocity squared
  // a descent is priced as hover: momentum theory has no solution in the vortex-ring state, and descending a
  // multicopter at 1-2 m/s costs about what hovering does
  const double ax = std::max(axial_m_s, 0.0);
  // the iterates x_0 = v_h, x_{k+1} = f(x_k); the result is x_30. f is a pure function of its argument, so once an
  // iterate repeats (a fixed point, or the two-value cycle rounding can settle into) every later one is known and
  // the loop can stop with exactly the x_30 it would have reached (hover converges in a few steps)
  double vi = std::sqrt(vh2);
  double before = NAN;  // x_{k-1}; NaN compares unequal, so a NaN input runs all iterations as before
  for (int k = 0; k < kInflowIterations; ++k) {
    const double next = 0.5 * (vi + vh2 / std::sqrt(edgewise_m_s * edgewise_m_s + (ax + vi) * (ax + vi)));
    if (next == vi) return vi;
    if (next == before) return (kInflowIterations - k - 1) % 2 == 0 ? next : vi;  // x_30 alternates between them
    before = vi;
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
