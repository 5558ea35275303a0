#pragma once
// Electrical power the rotors draw, from each rotor's thrust and the air through its disc, by momentum theory
// (Leishman, "Principles of Helicopter Aerodynamics", 2nd ed., ch. 2 hover and axial climb, ch. 5 Glauert's
// forward-flight inflow): a rotor giving thrust T with induced velocity v_i while the air meets its disc at v_ax
// (axial, from above: climb, or a disc tilted into forward flight) needs the ideal power T (v_i + v_ax) plus profile
// and non-ideal losses, sized by the figure of merit FM in hover (P_hover = T v_h / FM) and held at that thrust's
// hover value; the drive efficiency lumps the motor and ESC losses.
// So current rises in climbs (T v_ax), in accelerations (more thrust, power ~ T^1.5) and with speed (the tilted disc
// works against drag), and falls a little in cruise (translational lift: v_i drops as edgewise air arrives).
// ArduPilot SITL instead fits a current per motor (libraries/SITL/SIM_Frame.cpp, refCurrent at hover scaled by
// thrust); a physical model keeps climb and forward flight apart. Pure: a function of the state, no clock.
#include "dynamics/quad_dynamics.hpp"

namespace skyweave::autopilot {

/// Defaults: the UB-ANC paper's ~3 kg quadcopter flying ~30 min on 10,000 mAh: 15-inch (0.381 m) propellers, a
/// figure of merit of 0.65 (typical of small-rotor propellers, 0.5-0.7) and 85 % motor+ESC efficiency give
/// ~275 W in hover at sea level (about 18 A from a 4S pack), i.e. ~33 min to empty.
struct RotorPowerParams {
  double rotor_diameter_m = 0.381;
  double figure_of_merit = 0.65;
  double drive_efficiency = 0.85;
  /// ISA sea-level density; power in hover goes as 1 / sqrt(density).
  double air_density_kg_m3 = 1.225;
  /// Flight controller, GPS, radio and companion computer: drawn whether or not the motors run.
  double avionics_w = 4.0;
};

/// Ideal induced velocity (m/s) of one rotor disc of `disc_area_m2` giving `thrust_n`, with the air meeting the disc
/// at `axial_m_s` along its axis (positive from above) and `edgewise_m_s` in its plane (Glauert's formula, solved by
/// Newton's method from the hover value until a step no longer lowers it, so the result is the same on every machine).
double induced_velocity_m_s(double thrust_n, double axial_m_s, double edgewise_m_s, double disc_area_m2,
                            double air_density_kg_m3);

class RotorPowerModel {
 public:
  explicit RotorPowerModel(const RotorPowerParams& params = {});

  /// Electrical power (W) of all rotors plus avionics for this state (thrust per motor, velocity, attitude; still
  /// air). Motors at zero thrust draw nothing.
  double electrical_power_w(const QuadState& state) const;
  /// Shaft power (W) of one rotor.
  double rotor_shaft_power_w(double thrust_n, double axial_m_s, double edgewise_m_s) const;
  const RotorPowerParams& params() const { return params_; }

 private:
  // rotor_shaft_power_w of the four rotors at once (SSE2 builds), the same bits
  void shaft_powers_w(const std::array<double, 4>& thrust_n, double axial_m_s, double edgewise_m_s,
                      std::array<double, 4>& shaft_w) const;

  RotorPowerParams params_;
  double disc_area_m2_;
};

}  // namespace skyweave::autopilot
