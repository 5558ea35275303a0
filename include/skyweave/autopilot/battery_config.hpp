#pragma once
// The simulated battery pack of the built-in flight controller (CopterConfig::battery, the scenario's `battery:`;
// docs/scenario-format.md). The pack is the truth; ArduPilot's battery monitor (BATT_* parameters) measures it.
#include <cstdint>

namespace skyweave::autopilot {

/// Defaults: the UB-ANC paper's drone (about 3 kg, 10,000 mAh, about 30 minutes of flight) with a 4S LiPo.
struct BatteryConfig {
  /// Charge never runs out (ArduPilot SITL's default, SIM_BATT_CAP_AH = 0): the voltage still sags under load and
  /// the energy drawn is still counted. Only when a scenario asks for it (`battery: {unlimited: true}`).
  bool unlimited = false;
  double capacity_mah = 10000.0;
  /// LiPo cells in series: 4.2 V each when full (ArduPilot's SIM_BATT_VOLTAGE is the pack's full voltage).
  int cells = 4;
  /// Whole-pack internal resistance: the voltage drop is current x this (a 10 Ah 4S pack: ~5 mOhm a cell).
  double internal_resistance_ohm = 0.02;
  /// State of charge at boot, percent of capacity.
  double initial_charge_pct = 100.0;
};

}  // namespace skyweave::autopilot
