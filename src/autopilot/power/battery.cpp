#include "power/battery.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "skyweave/core/settings.hpp"

namespace skyweave::autopilot {
namespace {

struct CurvePoint {
  double charge_pct;
  double cell_v;
};
// a typical LiPo discharge curve at low rate: steep above 90 %, flat plateau 3.7-3.9 V, the knee below 10 %
constexpr std::array<CurvePoint, 14> kCellCurve{{{0.0, 3.00},
                                                 {2.0, 3.30},
                                                 {5.0, 3.55},
                                                 {10.0, 3.68},
                                                 {20.0, 3.73},
                                                 {30.0, 3.77},
                                                 {40.0, 3.80},
                                                 {50.0, 3.84},
                                                 {60.0, 3.87},
                                                 {70.0, 3.94},
                                                 {80.0, 4.02},
                                                 {90.0, 4.10},
                                                 {95.0, 4.15},
                                                 {100.0, 4.20}}};

}  // namespace

double lipo_cell_resting_voltage_v(double charge_pct) {
  const double c = std::clamp(charge_pct, 0.0, 100.0);
  for (size_t i = 1; i < kCellCurve.size(); ++i) {
    if (c <= kCellCurve[i].charge_pct) {
      const CurvePoint& a = kCellCurve[i - 1];
      const CurvePoint& b = kCellCurve[i];
      return a.cell_v + (b.cell_v - a.cell_v) * (c - a.charge_pct) / (b.charge_pct - a.charge_pct);
    }
  }
  return kCellCurve.back().cell_v;
}

Battery::Battery(const BatteryConfig& config) : config_(config) {
  if (!(config_.capacity_mah > 0.0) || !std::isfinite(config_.capacity_mah))
    throw ConfigError("battery: capacity_mah must be positive");
  if (config_.cells < 1) throw ConfigError("battery: cells must be at least 1");
  if (!(config_.internal_resistance_ohm >= 0.0) || !std::isfinite(config_.internal_resistance_ohm))
    throw ConfigError("battery: internal_resistance_ohm must be zero or positive");
  if (!(config_.initial_charge_pct >= 0.0 && config_.initial_charge_pct <= 100.0))
    throw ConfigError("battery: initial_charge_pct must be within 0..100");
  remaining_mah_ = config_.capacity_mah * config_.initial_charge_pct / 100.0;
  voltage_v_ = resting_voltage_v();
}

double Battery::charge_pct() const {
  return config_.unlimited ? 100.0 : std::max(0.0, 100.0 * remaining_mah_ / config_.capacity_mah);
}

double Battery::resting_voltage_v() const { return config_.cells * lipo_cell_resting_voltage_v(charge_pct()); }

void Battery::draw(double power_w, double dt_s) {
  const double v_rest = resting_voltage_v();
  const double r = config_.internal_resistance_ohm;
  const double p = std::max(power_w, 0.0);
  // R I^2 - V_rest I + P = 0, the smaller root; beyond the pack's maximum power (V_rest^2 / 4R) it gives what it can
  double i = 0.0;
  if (r > 0.0) {
    const double disc = v_rest * v_rest - 4.0 * r * p;
    i = disc > 0.0 ? (v_rest - std::sqrt(disc)) / (2.0 * r) : v_rest / (2.0 * r);
  } else {
    i = v_rest > 0.0 ? p / v_rest : 0.0;
  }
  if (empty()) i = 0.0;
  const double v = empty() ? 0.0 : v_rest - r * i;
  const double mah = i * dt_s * (1000.0 / 3600.0);
  consumed_mah_ += mah;
  energy_j_ += v * i * dt_s;
  if (!config_.unlimited) remaining_mah_ = std::max(0.0, remaining_mah_ - mah);
  // current and voltage as at the end of the period: a pack that ran out during it delivers nothing now (the monitor
  // reads at 10 Hz, so the period can be a tenth of a second)
  current_a_ = empty() ? 0.0 : i;
  voltage_v_ = empty() ? 0.0 : v;
}

}  // namespace skyweave::autopilot
