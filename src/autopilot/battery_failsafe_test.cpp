// The battery failsafe on the simulated pack (ArduPilot AP_BattMonitor::check_failsafes, Copter events.cpp
// handle_battery_failsafe): a small battery, hover until BATT_LOW_VOLT / BATT_CRT_MAH acts; and what happens when
// nothing acts. Through MAVLink only (BATTERY_STATUS, SYS_STATUS, STATUSTEXT, HEARTBEAT).
#include <gtest/gtest.h>

#include "copter_test_support.hpp"
#include "power/barometer.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

CopterConfig small_battery(double capacity_mah, std::vector<std::pair<std::string, double>> params) {
  CopterConfig cfg = Gcs::make_config();
  cfg.battery.capacity_mah = capacity_mah;
  cfg.param_overrides = std::move(params);
  return cfg;
}

bool text_starts(const Gcs& g, const std::string& prefix) {
  for (const auto& s : g.texts)
    if (s.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(BatteryFailsafe, LowVoltageReturnsHomeAndLands) {
  // 1000 mAh at ~18 A: three minutes; 3.7 V a cell under load is reached with ~35 % left, BATT_LOW_TIMER 10 s later RTL
  Gcs g(small_battery(1000, {{"BATT_LOW_VOLT", 14.8}, {"BATT_FS_LOW_ACT", 2}, {"RTL_ALT", 1000}}));
  g.keep_frames = true;
  g.take_off_guided(10.0f);
  g.go_to_relative(30, 0, 10);
  const double t = g.run_until([&] { return g.copter.truth().mode_name == "RTL"; }, 180.0);
  ASSERT_GT(t, 0.0);
  EXPECT_TRUE(text_starts(g, "Battery 1 is low"));
  g.run(0.1);
  EXPECT_EQ(g.heartbeat->system_status, 5);  // CRITICAL
  const auto status = g.received<mavlink::BatteryStatus>();
  ASSERT_FALSE(status.empty());
  const mavlink::BatteryStatus& last = status.back();
  EXPECT_LT(last.voltages[0], 14800 + 300);        // near BATT_LOW_VOLT (mV) under load
  EXPECT_GT(last.current_battery, 1000);          // > 10 A (cA)
  EXPECT_GT(last.current_consumed, 600);          // mAh
  EXPECT_LT(last.battery_remaining, 40);          // percent of BATT_CAPACITY (set to the pack's 1000 mAh)
  EXPECT_GT(last.energy_consumed, 0);
  const auto sys = g.received<mavlink::SysStatus>();
  ASSERT_FALSE(sys.empty());
  EXPECT_EQ(sys.back().battery_remaining, last.battery_remaining);
  // home and disarmed before the pack is empty
  const double landed = g.run_until([&] { return !g.copter.truth().armed; }, 90.0);
  ASSERT_GT(landed, 0.0);
  EXPECT_LT(g.pos().head<2>().norm(), 2.0);
  EXPECT_FALSE(text_starts(g, "Battery 1 is empty"));
}

TEST(BatteryFailsafe, CriticalCapacityLands) {
  Gcs g(small_battery(400, {{"BATT_LOW_MAH", 120}, {"BATT_CRT_MAH", 80}, {"BATT_FS_LOW_ACT", 2}, {"BATT_FS_CRT_ACT", 1}}));
  g.take_off_guided(10.0f);
  ASSERT_GT(g.run_until([&] { return g.copter.truth().mode_name == "RTL"; }, 120.0), 0.0);  // low first
  ASSERT_GT(g.run_until([&] { return g.copter.truth().mode_name == "LAND"; }, 60.0), 0.0);  // then critical
  EXPECT_TRUE(text_starts(g, "Battery 1 is critical"));
}

TEST(BatteryFailsafe, WithoutAnActionTheFlightEndsWhenThePackIsEmpty) {
  // ArduCopter's default BATT_FS_LOW_ACT 0 only warns; the motors stop when the charge is gone
  Gcs g(small_battery(150, {{"BATT_LOW_MAH", 50}}));
  g.take_off_guided(10.0f);
  const double t = g.run_until([&] { return !g.copter.truth().armed; }, 120.0);
  ASSERT_GT(t, 0.0);
  g.step();
  EXPECT_TRUE(text_starts(g, "Battery 1 is low"));
  EXPECT_TRUE(text_starts(g, "Battery 1 is empty"));
  EXPECT_EQ(g.copter.truth().battery_voltage_v, 0.0);
  EXPECT_GT(g.copter.truth().consumed_mah, 149.0);
}

// The battery failsafe re-evaluates only when a reading, a parameter or its flags change, or a low voltage's
// BATT_LOW_TIMER runs out (failsafe.cpp): these catch a check that waits for the next 10 Hz battery read instead.
TEST(BatteryFailsafe, ParameterSetInFlightActsInTheSameLoop) {
  Gcs g(small_battery(5000, {{"BATT_FS_LOW_ACT", 2}}));
  g.take_off_guided(10.0f);
  g.run(2.0);
  ASSERT_FALSE(text_starts(g, "Battery 1 is low"));
  g.set_param("BATT_LOW_MAH", 4990.0f);  // already less than that left: low at once
  const double t = g.run_until([&] { return text_starts(g, "Battery 1 is low"); }, 1.0);
  ASSERT_GE(t, 0.0);
  EXPECT_LE(t, 2 * g.copter.loop_period().seconds() + 1e-9);
}

TEST(BatteryFailsafe, LowVoltageActsWhenItsTimerRunsOutToTheLoop) {
  Gcs g(small_battery(5000, {{"BATT_FS_LOW_ACT", 2}, {"BATT_LOW_TIMER", 2}}));
  g.take_off_guided(10.0f);
  g.run(2.0);
  g.set_param("BATT_LOW_VOLT", 30.0f);  // above the pack's voltage from this loop on: low once 2 s have passed
  const double t = g.run_until([&] { return text_starts(g, "Battery 1 is low"); }, 5.0);
  const double loop_s = g.copter.loop_period().seconds();
  ASSERT_GE(t, 0.0);
  EXPECT_GE(t, 2.0 - loop_s - 1e-9);
  EXPECT_LE(t, 2.0 + loop_s + 1e-9);  // not at the 10 Hz battery read after it
}

TEST(BatteryFailsafe, HoverCurrentAndEnergyReachTheTruth) {
  Gcs g;
  g.take_off_guided(10.0f);
  g.run(5.0);
  const VehicleTruth& t = g.copter.truth();
  EXPECT_GT(t.current_a, 15.0);
  EXPECT_LT(t.current_a, 22.0);
  EXPECT_GT(t.battery_voltage_v, 16.0);
  // ~275 W for ~15 s of flight plus the take-off climb
  EXPECT_GT(t.energy_j, 3000.0);
  EXPECT_LT(t.energy_j, 8000.0);
  EXPECT_NEAR(t.pressure_pa, isa_pressure_pa(kHome.alt_m + 10.0), 10.0);
}

}  // namespace
}  // namespace skyweave::autopilot
