// The paper's three-MAV mission flown end to end through MAVLink and the range network.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "run_helpers.hpp"
#include "skyweave/analysis/run_data.hpp"

namespace skyweave::testing {
namespace {

class ThreeMav : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(run_scenario("scenarios/three-mav.yaml", "three-mav-a"));
    run_ = new analysis::RunData(analysis::load_run(*dir_));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static std::string* dir_;
  static analysis::RunData* run_;
};
std::string* ThreeMav::dir_ = nullptr;
analysis::RunData* ThreeMav::run_ = nullptr;

TEST_F(ThreeMav, EveryMavArmsTakesOffLandsDisarmsInOrder) {
  for (MavId m = 1; m <= 3; ++m) {
    const double arm = first_event(*run_, m, "ARM"), takeoff = first_event(*run_, m, "TAKEOFF");
    const double land = first_event(*run_, m, "LAND"), disarm = first_event(*run_, m, "DISARM");
    SCOPED_TRACE("MAV " + std::to_string(m));
    ASSERT_GE(arm, 0);
    EXPECT_GT(takeoff, arm);
    EXPECT_GT(land, takeoff);
    EXPECT_GE(disarm, land);
    EXPECT_GE(first_event(*run_, m, "MISSION_END"), disarm);
  }
}

TEST_F(ThreeMav, EachMavStartsOnlyAfterThePreviousReachedItsLoiterPoint) {
  for (MavId m = 2; m <= 3; ++m) {
    const double prev_loiter = first_event(*run_, m - 1, "loiter_start");
    ASSERT_GT(prev_loiter, 0);
    EXPECT_GT(first_event(*run_, m, "ARM"), prev_loiter) << "MAV " << m;
    EXPECT_LT(first_event(*run_, m, "ARM"), prev_loiter + 2.0) << "MAV " << m << " should start within ~1 s of the first message";
  }
}

TEST_F(ThreeMav, ClimbDescentAndLoiterTimesAreArduCopterLike) {
  // per-MAV time series of relative altitude from telemetry.csv
  std::ifstream in(*dir_ + "/telemetry.csv");
  std::string line;
  std::getline(in, line);
  std::map<MavId, std::vector<std::pair<double, double>>> alt;
  while (std::getline(in, line)) {
    const auto c = analysis::split_csv_line(line);
    alt[static_cast<MavId>(std::stoi(c[1]))].emplace_back(std::stod(c[0]), std::stod(c[5]));
  }
  for (MavId m = 1; m <= 3; ++m) {
    SCOPED_TRACE("MAV " + std::to_string(m));
    const double liftoff = first_event(*run_, m, "TAKEOFF");
    double at_4_75 = -1;
    for (const auto& [t, a] : alt[m])
      if (t > liftoff && a >= 4.75) {
        at_4_75 = t;
        break;
      }
    ASSERT_GT(at_4_75, 0);
    EXPECT_GE(at_4_75 - liftoff, 2.5);
    EXPECT_LE(at_4_75 - liftoff, 6.0);

    const double loiter_start = first_event(*run_, m, "loiter_start");
    const double loiter_end = first_event(*run_, m, "loiter_end");
    EXPECT_NEAR(loiter_end - loiter_start, 20.0, 0.2);
    for (const auto& [t, a] : alt[m]) {
      if (t > loiter_start && t < loiter_end) {
        ASSERT_NEAR(a, 5.0, 0.5) << "t=" << t;
      }
    }

    const double touchdown = first_event(*run_, m, "LAND");
    EXPECT_GE(touchdown - loiter_end, 9.0);
    EXPECT_LE(touchdown - loiter_end, 13.0);
  }
}

double isa_pressure_pa(double alt_m) { return 101325.0 * std::pow(1.0 - 0.0065 * alt_m / 288.15, 5.25588); }

TEST_F(ThreeMav, SensorColumnsFollowTheFlight) {
  std::ifstream in(*dir_ + "/telemetry.csv");
  std::string line;
  std::getline(in, line);
  ASSERT_TRUE(line.ends_with(",mode,armed,current_a,energy_j,pressure_pa,speed_m_s,battery_v")) << line;
  struct Sums {
    double climb_a = 0, hover_a = 0;
    int climb_n = 0, hover_n = 0;
    double last_energy_j = 0;
  };
  std::map<MavId, Sums> sums;
  while (std::getline(in, line)) {
    const auto c = analysis::split_csv_line(line);
    ASSERT_EQ(c.size(), 19u) << line;
    const MavId m = static_cast<MavId>(std::stoi(c[1]));
    const double t = std::stod(c[0]), alt_amsl = std::stod(c[4]);
    const double vn = std::stod(c[6]), ve = std::stod(c[7]), vd = std::stod(c[8]);
    const double current = std::stod(c[14]), energy = std::stod(c[15]), pressure = std::stod(c[16]);
    const double speed = std::stod(c[17]), volts = std::stod(c[18]);
    SCOPED_TRACE(line);
    Sums& s = sums[m];
    ASSERT_GE(energy, s.last_energy_j);  // energy drawn only grows
    s.last_energy_j = energy;
    EXPECT_NEAR(speed, std::hypot(vn, ve), 0.002);
    EXPECT_NEAR(pressure, isa_pressure_pa(alt_amsl), 8.0);  // the barometer: ISA plus 1.2 Pa (sd) of noise
    EXPECT_GT(volts, 15.5);  // a full 4S pack sagging a little under load
    EXPECT_LE(volts, 16.8);
    if (vd < -1.0) {
      s.climb_a += current;
      ++s.climb_n;
    }
    if (t > first_event(*run_, m, "loiter_start") + 2 && t < first_event(*run_, m, "loiter_end")) {
      s.hover_a += current;
      ++s.hover_n;
    }
  }
  const auto summary = nlohmann::json::parse(read_file(*dir_ + "/summary.json"));
  for (MavId m = 1; m <= 3; ++m) {
    SCOPED_TRACE("MAV " + std::to_string(m));
    const Sums& s = sums[m];
    ASSERT_GT(s.climb_n, 5);
    ASSERT_GT(s.hover_n, 100);
    const double hover_a = s.hover_a / s.hover_n, climb_a = s.climb_a / s.climb_n;
    EXPECT_GT(hover_a, 15.0);  // ~275 W in hover from ~16.5 V
    EXPECT_LT(hover_a, 21.0);
    EXPECT_GT(climb_a, hover_a + 1.0);  // ~2.4 A more at the take-off climb
    const auto& mav = summary["mavs"][m - 1];
    EXPECT_NEAR(mav["energy_j"].get<double>(), s.last_energy_j, 50.0);
    // ~45 s airborne at ~275 W
    EXPECT_GT(mav["energy_j"].get<double>(), 0.8 * 275.0 * mav["flight_time_s"].get<double>());
    // up 5 m, 5 m east, (turn), down 5 m
    EXPECT_GT(mav["path_length_m"].get<double>(), 13.0);
    EXPECT_LT(mav["path_length_m"].get<double>(), 20.0);
    EXPECT_LT(mav["turning_deg"].get<double>(), 60.0);
    EXPECT_NEAR(mav["energy_linear_model_j"].get<double>(),
                0.1164 * mav["path_length_m"].get<double>() + 0.0173 * mav["turning_deg"].get<double>(), 1e-9);
  }
}

TEST_F(ThreeMav, PacketsAreRecordedWithDistances) {
  size_t from1 = 0;
  for (const auto& p : run_->packets) {
    EXPECT_GT(p.distance_m, 0.0);
    if (p.src == 1 && p.dst == 2) {
      ++from1;
      EXPECT_TRUE(p.rx_time_s.has_value());
      EXPECT_NEAR(*p.rx_time_s - p.tx_time_s, 0.001, 1e-6);
    }
  }
  EXPECT_GE(from1, 20u);  // one a second through the 20 s loiter
}

TEST_F(ThreeMav, TlogsHoldTimestampedFrames) {
  const std::string tlog = read_file(*dir_ + "/mav-1.tlog");
  ASSERT_GT(tlog.size(), 1000u);
  // first record: 8-byte big-endian timestamp after the sim epoch, then a v2 frame
  uint64_t ts = 0;
  for (int i = 0; i < 8; ++i) ts = (ts << 8) | static_cast<uint8_t>(tlog[i]);
  EXPECT_GE(ts, 1767225600ULL * 1000000ULL);
  EXPECT_EQ(static_cast<uint8_t>(tlog[8]), 0xFD);
}

TEST_F(ThreeMav, SameSeedGivesByteIdenticalOutputs) {
  const std::string again = run_scenario("scenarios/three-mav.yaml", "three-mav-b");
  for (const char* f : {"events.csv", "telemetry.csv", "packets.csv", "mav-2.tlog"})
    EXPECT_EQ(read_file(*dir_ + "/" + f), read_file(again + "/" + f)) << f;
}

}  // namespace
}  // namespace skyweave::testing
