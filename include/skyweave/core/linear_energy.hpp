#pragma once
// The linear energy model of the UB-ANC Emulator paper (Modares, Mastronarde, Dantu, Int. J. Micro Air Vehicles
// 11, 2019, section "Minimum energy path planning"): E = a * metres flown + b * degrees turned, the turn at a
// waypoint being its deflection angle (0 straight on, 180 a U-turn). The paper's a = 0.1164 and b = 0.0173 are
// labelled "J/m" and "J/deg" but are far below any real quadrotor's energy per metre; they are kept as "paper units"
// for reproduction, and only their ratio (b / a: a 90 degree turn costs as much as about 13.4 m of straight flight)
// shapes the plans. In core because the planner (planning) prices plans with it and the engine (summary.json)
// reports its prediction for the path each MAV flew.
namespace skyweave {

struct LinearEnergyModel {
  double a_j_per_m = 0.1164;
  double b_j_per_deg = 0.0173;
  double energy_j(double length_m, double turning_deg) const { return a_j_per_m * length_m + b_j_per_deg * turning_deg; }
};

}  // namespace skyweave
