// The power model, battery and barometer: plausible figures for the UB-ANC paper's drone (about 3 kg, 10,000 mAh,
// about 30 minutes of flight) and the orderings that make energy follow the flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "copter_test_support.hpp"
#include "dynamics/quad_dynamics.hpp"
#include "power/barometer.hpp"
#include "power/battery.hpp"
#include "power/rotor_power.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kWeightN = QuadParams{}.mass_kg * QuadParams{}.gravity_m_s2;

QuadState flying(double thrust_total_n, const Vec3& velocity_ned_m_s, double pitch_rad = 0.0) {
  QuadState s;
  s.on_ground = false;
  s.position_ned_m = Vec3(0, 0, -10);
  s.velocity_ned_m_s = velocity_ned_m_s;
  s.attitude = quaternion_from_euler(0.0, pitch_rad, 0.0);
  s.motor_thrust_n.fill(thrust_total_n / 4.0);
  return s;
}

TEST(RotorPower, HoverIsHundredsOfWatts) {
  const RotorPowerModel m;
  const double hover_w = m.electrical_power_w(flying(kWeightN, Vec3::Zero()));
  EXPECT_GT(hover_w, 200.0);
  EXPECT_LT(hover_w, 350.0);
  // ideal (momentum theory) power of four 15-inch discs carrying 3 kg: T^1.5 / sqrt(2 rho A) = 151 W
  const double ideal_w = 4.0 * std::pow(kWeightN / 4.0, 1.5) / std::sqrt(2.0 * 1.225 * kPi * 0.25 * 0.381 * 0.381);
  EXPECT_NEAR(ideal_w, 151.0, 1.0);
  EXPECT_NEAR(hover_w, ideal_w / (0.65 * 0.85) + 4.0, 0.5);
}

TEST(RotorPower, ClimbCostsMoreThanHoverAndDescentLess) {
  const RotorPowerModel m;
  const double hover_w = m.electrical_power_w(flying(kWeightN, Vec3::Zero()));
  const double climb_w = m.electrical_power_w(flying(kWeightN, Vec3(0, 0, -2.5)));  // WPNAV_SPEED_UP
  const double descent_w = m.electrical_power_w(flying(kWeightN, Vec3(0, 0, 1.5)));
  // momentum theory in axial climb at V: induced velocity -V/2 + sqrt(V^2/4 + v_h^2), so the ideal power grows by
  // T (V/2 + sqrt(V^2/4 + v_h^2) - v_h): 41 W at 2.5 m/s, 48 W electrical
  const double vh = std::sqrt(kWeightN / 4.0 / (2.0 * 1.225 * kPi * 0.25 * 0.381 * 0.381));
  const double rise_w = kWeightN * (1.25 + std::sqrt(1.25 * 1.25 + vh * vh) - vh) / 0.85;
  EXPECT_NEAR(climb_w - hover_w, rise_w, 0.1);
  EXPECT_GT(rise_w, 45.0);
  EXPECT_LT(descent_w, hover_w);
  EXPECT_GT(descent_w, 0.4 * hover_w);
}

TEST(RotorPower, AccelerationRaisesPower) {
  const RotorPowerModel m;
  const double hover_w = m.electrical_power_w(flying(kWeightN, Vec3::Zero()));
  // accelerating at 2.5 m/s^2 (WPNAV_ACCEL) tilted 14 deg: thrust = m sqrt(g^2 + a^2)
  const double tilt = std::atan2(2.5, 9.80665);
  const double accel_w = m.electrical_power_w(flying(kWeightN / std::cos(tilt), Vec3::Zero(), -tilt));
  EXPECT_GT(accel_w, hover_w * 1.04);  // power ~ thrust^1.5: 1.032^1.5
}

TEST(RotorPower, ForwardFlightAtFiveMetresPerSecondIsNearHover) {
  const RotorPowerModel m;
  const double hover_w = m.electrical_power_w(flying(kWeightN, Vec3::Zero()));
  // 5 m/s (the paper's coverage speed) level, nose down 3 deg against the drag
  const double tilt = 3.0 * kPi / 180.0;
  const double cruise_w = m.electrical_power_w(flying(kWeightN / std::cos(tilt), Vec3(5, 0, 0), -tilt));
  // translational lift makes moderate cruise cheaper than hover; the tilted disc's work against drag costs some back
  EXPECT_LT(cruise_w, hover_w);
  EXPECT_GT(cruise_w, 0.6 * hover_w);
  const double fast_w = m.electrical_power_w(flying(kWeightN / std::cos(5 * tilt), Vec3(15, 0, 0), -5 * tilt));
  EXPECT_GT(fast_w, cruise_w);
}

TEST(RotorPower, StoppedMotorsDrawOnlyTheAvionics) {
  const RotorPowerModel m;
  EXPECT_DOUBLE_EQ(m.electrical_power_w(QuadState{}), RotorPowerParams{}.avionics_w);
}

TEST(RotorPower, InducedVelocityFallsWithEdgewiseSpeed) {
  const double a = kPi * 0.25 * 0.381 * 0.381;
  const double vh = induced_velocity_m_s(7.35, 0, 0, a, 1.225);
  EXPECT_NEAR(vh, std::sqrt(7.35 / (2 * 1.225 * a)), 1e-6);
  // far above v_h: v_i -> v_h^2 / V (Glauert)
  EXPECT_NEAR(induced_velocity_m_s(7.35, 0, 30, a, 1.225), vh * vh / 30.0, 0.02);
  EXPECT_LT(induced_velocity_m_s(7.35, 2.0, 0, a, 1.225), vh);  // climbing: the air arrives faster
}

// the damped fixed-point iteration the model used before its Newton solve (30 steps from v_h)
double induced_velocity_damped(double thrust_n, double axial_m_s, double edgewise_m_s, double area_m2, double rho) {
  const double vh2 = thrust_n / (2.0 * rho * area_m2);
  const double ax = std::max(axial_m_s, 0.0);
  double vi = std::sqrt(vh2);
  for (int k = 0; k < 30; ++k) vi = 0.5 * (vi + vh2 / std::sqrt(edgewise_m_s * edgewise_m_s + (ax + vi) * (ax + vi)));
  return vi;
}

TEST(RotorPower, InducedVelocitySolvesGlauertsEquation) {
  const double a = kPi * 0.25 * 0.381 * 0.381;
  int checked = 0;
  for (double thrust_n = 0.0371; thrust_n < 20.0; thrust_n += 0.0371)
    for (double axial_m_s : {-2.0, -0.013, 0.0, 1e-9, 0.3, 2.5, 7.0})
      for (double edgewise_m_s : {0.0, 1e-7, 0.02, 0.5, 3.0, 5.0, 15.0, 30.0}) {
        const double vi = induced_velocity_m_s(thrust_n, axial_m_s, edgewise_m_s, a, 1.225);
        const double vh2 = thrust_n / (2.0 * 1.225 * a);
        const double ax = std::max(axial_m_s, 0.0);
        // v_i sqrt(edgewise^2 + (axial + v_i)^2) = v_h^2, to rounding
        ASSERT_NEAR(vi * std::sqrt(edgewise_m_s * edgewise_m_s + (ax + vi) * (ax + vi)), vh2, 1e-13 * vh2)
            << thrust_n << " N, axial " << axial_m_s << ", edgewise " << edgewise_m_s;
        // and what the damped iteration converged to (it is slowest far from hover: 1e-9 there after 30 steps)
        ASSERT_NEAR(vi, induced_velocity_damped(thrust_n, axial_m_s, edgewise_m_s, a, 1.225), 1e-9 * std::sqrt(vh2));
        ++checked;
      }
  EXPECT_GT(checked, 30000);
  EXPECT_EQ(induced_velocity_m_s(0.0, 1.0, 1.0, a, 1.225), 0.0);
  EXPECT_TRUE(std::isnan(induced_velocity_m_s(7.35, 0.0, NAN, a, 1.225)));
}

TEST(Battery, VoltageFallsWithChargeAndSagsUnderLoad) {
  Battery b;
  EXPECT_NEAR(b.voltage_v(), 16.8, 1e-9);  // 4S full
  b.draw(0.0, 1.0);
  const double rest_full = b.voltage_v();
  b.draw(300.0, 1.0);
  EXPECT_NEAR(rest_full - b.voltage_v(), b.current_a() * 0.02, 1e-9);
  EXPECT_NEAR(b.voltage_v() * b.current_a(), 300.0, 1e-6);  // the pack delivers the power asked for
  // half the charge gone: the resting voltage is on the plateau, 3.84 V a cell
  Battery half(BatteryConfig{.initial_charge_pct = 50.0});
  EXPECT_NEAR(half.resting_voltage_v(), 4 * 3.84, 1e-9);
  half.draw(300.0, 1.0);
  EXPECT_GT(half.current_a(), b.current_a());  // same power from a lower voltage
}

TEST(Battery, CountsChargeAndEnergy) {
  Battery b;
  for (int i = 0; i < 3600; ++i) b.draw(250.0, 1.0);  // one hour at 250 W would need 15+ Ah: more than it has
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.voltage_v(), 0.0);
  EXPECT_NEAR(b.consumed_mah(), 10000.0, 20.0);
  // 10 Ah of a 4S pack hold about 150 Wh
  EXPECT_GT(b.energy_j() / 3600.0, 140.0);
  EXPECT_LT(b.energy_j() / 3600.0, 160.0);
}

TEST(Battery, UnlimitedKeepsItsChargeButCountsEnergy) {
  Battery b(BatteryConfig{.unlimited = true});
  for (int i = 0; i < 7200; ++i) b.draw(250.0, 1.0);
  EXPECT_FALSE(b.empty());
  EXPECT_EQ(b.charge_pct(), 100.0);
  EXPECT_NEAR(b.energy_j(), 250.0 * 7200, 1.0);
}

TEST(Battery, RejectsBadConfiguration) {
  EXPECT_THROW(Battery(BatteryConfig{.capacity_mah = 0}), ConfigError);
  EXPECT_THROW(Battery(BatteryConfig{.cells = 0}), ConfigError);
  EXPECT_THROW(Battery(BatteryConfig{.internal_resistance_ohm = -1}), ConfigError);
  EXPECT_THROW(Battery(BatteryConfig{.initial_charge_pct = 101}), ConfigError);
}

TEST(Battery, PaperDroneHoversAboutThirtyMinutes) {
  // the physics, not a 30-minute run: hover power from the rotor model, drawn from the default pack until the
  // loaded voltage reaches BATT_LOW_VOLT (3.5 V a cell) or the pack is empty
  const RotorPowerModel m;
  const double hover_w = m.electrical_power_w(flying(kWeightN, Vec3::Zero()));
  Battery b;
  double t_s = 0.0;
  while (b.voltage_v() >= 3.5 * 4 && t_s < 7200.0) {
    b.draw(hover_w, 0.1);
    t_s += 0.1;
  }
  EXPECT_GT(t_s / 60.0, 27.0);
  EXPECT_LT(t_s / 60.0, 36.0);
  EXPECT_GT(b.current_a(), 15.0);  // ~18 A from a 4S pack in hover
  EXPECT_LT(b.current_a(), 25.0);
}

TEST(BatteryMonitor, ReadsAtTenHertzAndCountsEveryLoopsTime) {
  // AP_BattMonitor::read at 10 Hz: the first loop reads, then every 40th at 400 Hz, each over the loops since the
  // last read. Disarmed on the ground only the avionics draw (RotorPowerParams::avionics_w, P = V I exactly).
  testing::Gcs g;
  const double dt_s = 1.0 / 400.0, avionics_w = RotorPowerParams{}.avionics_w;
  g.step();
  const VehicleTruth& t = g.copter.truth();
  EXPECT_NEAR(t.energy_j, avionics_w * dt_s, 1e-12);
  EXPECT_NEAR(t.current_a * t.battery_voltage_v, avionics_w, 1e-9);
  const double first_j = t.energy_j, first_mah = t.consumed_mah;
  for (int loop = 2; loop <= 40; ++loop) {
    g.step();
    ASSERT_EQ(g.copter.truth().energy_j, first_j) << "loop " << loop;
    ASSERT_EQ(g.copter.truth().consumed_mah, first_mah) << "loop " << loop;
  }
  g.step();  // loop 41: loops 2..41 at once
  EXPECT_NEAR(g.copter.truth().energy_j, avionics_w * 41 * dt_s, 1e-9);
  for (int loop = 42; loop <= 4001; ++loop) g.step();
  EXPECT_NEAR(g.copter.truth().energy_j, avionics_w * 4001 * dt_s, 1e-9);
}

TEST(BatteryMonitor, ReadPeriodIsInWholeLoopsAtOtherLoopRates) {
  CopterConfig cfg = testing::Gcs::make_config();
  cfg.loop_rate_hz = 50.0;  // reads every 5th loop
  testing::Gcs g(cfg);
  const double avionics_w = RotorPowerParams{}.avionics_w;
  for (int loop = 1; loop <= 5; ++loop) g.step();
  EXPECT_NEAR(g.copter.truth().energy_j, avionics_w * 1 / 50.0, 1e-12);
  g.step();
  EXPECT_NEAR(g.copter.truth().energy_j, avionics_w * 6 / 50.0, 1e-12);
}

TEST(Barometer, IsaAtSeaLevelAndHundredMetres) {
  EXPECT_NEAR(isa_pressure_pa(0.0), 101325.0, 1e-9);
  EXPECT_NEAR(isa_pressure_pa(100.0), 100129.4, 0.5);  // ICAO standard atmosphere table
  EXPECT_NEAR(isa_pressure_pa(1000.0), 89874.6, 1.0);
  EXPECT_NEAR(isa_temperature_c(0.0), 15.0, 1e-9);
  EXPECT_NEAR(isa_temperature_c(1000.0), 8.5, 1e-9);
}

TEST(Barometer, NoiseIsSmallAndSeeded) {
  Barometer a(42), b(42), c(43);
  double sum = 0, sum2 = 0;
  bool differs = false;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const SimTime t = SimTime::from_seconds(0.1 * i);
    a.update(t, 100.0);
    b.update(t, 100.0);
    c.update(t, 100.0);
    EXPECT_EQ(a.pressure_pa(), b.pressure_pa());
    differs |= a.pressure_pa() != c.pressure_pa();
    const double d = a.pressure_pa() - isa_pressure_pa(100.0);
    sum += d;
    sum2 += d * d;
  }
  EXPECT_TRUE(differs);
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 0.1 * 11.9, 0.15);  // 0.1 m of altitude noise, ~11.9 Pa/m at 100 m
  EXPECT_NEAR(sum / n, 0.0, 0.1);
}

TEST(Barometer, SamplesAtItsOwnRate) {
  Barometer b(1);
  b.update(SimTime::from_seconds(0.0), 0.0);
  const double first = b.pressure_pa();
  b.update(SimTime::from_seconds(0.05), 500.0);  // within the 0.1 s period: unchanged
  EXPECT_EQ(b.pressure_pa(), first);
  b.update(SimTime::from_seconds(0.1), 500.0);
  EXPECT_NEAR(b.pressure_pa(), isa_pressure_pa(500.0), 10.0);
}

TEST(RotorPower, AllRotorsAtOnceHaveTheBitsOfEachRotorsShaftPower) {
  // electrical_power_w computes the four rotors two at a time: the sum of rotor_shaft_power_w, bit for bit, for
  // thrusts from none (and invalid) to full, in climb, descent, cruise and tilt
  const RotorPowerModel m;
  const double nan = std::nan("");
  const std::array<std::array<double, 4>, 5> thrusts{{{0.0, 0.0, 0.0, 0.0},
                                                       {7.3, 7.4, 7.5, 7.6},
                                                       {0.0, -1.0, 12.0, 18.8},
                                                       {nan, 3.0, 0.5, 9.0},
                                                       {18.9, 0.001, 5.0, -0.0}}};
  int compared = 0;
  for (const auto& t : thrusts) {
    for (const Vec3& v : {Vec3(0, 0, 0), Vec3(0, 0, -3), Vec3(0, 0, 2), Vec3(12, -4, 0.5), Vec3(30, 0, -1)}) {
      for (const double pitch : {0.0, -0.4, 0.7}) {
        QuadState s = flying(kWeightN, v, pitch);
        s.motor_thrust_n = t;
        const Vec3 v_body = s.attitude.conjugate() * s.velocity_ned_m_s;
        double shaft_w = 0.0;
        for (double thrust_n : t) shaft_w += m.rotor_shaft_power_w(thrust_n, -v_body.z(), v_body.head<2>().norm());
        const double expected = shaft_w / m.params().drive_efficiency + m.params().avionics_w;
        const double got = m.electrical_power_w(s);
        EXPECT_EQ(std::memcmp(&expected, &got, sizeof got), 0) << expected << " vs " << got;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 5 * 5 * 3);
}

}  // namespace
}  // namespace skyweave::autopilot
