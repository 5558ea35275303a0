#pragma once
// A LiPo pack after ArduPilot SITL's battery (libraries/SITL/SIM_Battery.cpp): the resting voltage follows the state
// of charge along a per-cell discharge curve, the terminal voltage sags by current x internal resistance, charge is
// counted in mAh. It is asked for power (the rotors' electrical power), not current, and finds the current that
// delivers it at the sagging terminal voltage (P = V I, V = V_rest - R I), so a flat pack draws more current for the
// same flight, as a real one does. Pure: time is the dt passed to draw().
#include "skyweave/autopilot/battery_config.hpp"

namespace skyweave::autopilot {

/// Resting voltage of one LiPo cell at `charge_pct` (0..100) percent state of charge.
double lipo_cell_resting_voltage_v(double charge_pct);

class Battery {
 public:
  /// Throws ConfigError for a non-positive capacity or resistance below zero, or no cells.
  explicit Battery(const BatteryConfig& config = {});

  /// Delivers `power_w` for `dt_s` seconds.
  void draw(double power_w, double dt_s);

  /// Current of the last draw (0 once the pack is empty).
  double current_a() const { return current_a_; }
  /// Terminal voltage under the last draw's load (0 once the pack is empty).
  double voltage_v() const { return voltage_v_; }
  double resting_voltage_v() const;
  double consumed_mah() const { return consumed_mah_; }
  /// Electrical energy delivered since boot, joules (integral of V I dt).
  double energy_j() const { return energy_j_; }
  /// Remaining charge, percent of capacity (100 for an unlimited pack).
  double charge_pct() const;
  /// No charge left (never for an unlimited pack): the pack cannot drive the motors.
  bool empty() const { return !config_.unlimited && remaining_mah_ <= 0.0; }
  const BatteryConfig& config() const { return config_; }

 private:
  BatteryConfig config_;
  double remaining_mah_;
  double current_a_ = 0.0;
  double voltage_v_;
  double consumed_mah_ = 0.0;
  double energy_j_ = 0.0;
};

}  // namespace skyweave::autopilot
