// The lost-companion failsafe (CopterConfig::companion_failsafe): the flight controller notices over MAVLink alone
// that its onboard computer's HEARTBEATs stopped, and lands or returns as configured.
#include <gtest/gtest.h>

#include <cmath>

#include "copter_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;
using Action = CompanionFailsafe::Action;

constexpr int kHeartbeatStatusCritical = 5;  // MAV_STATE_CRITICAL
constexpr int kHeartbeatStatusActive = 4;    // MAV_STATE_ACTIVE

/// The ground-station harness plus a companion computer on the same link (the vehicle's system id, component
/// MAV_COMP_ID_ONBOARD_COMPUTER) that sends a HEARTBEAT every second while `alive`.
struct CompanionRig {
  explicit CompanionRig(Action action, uint8_t companion_sysid = 1, uint8_t companion_type = 18)
      : g(config(action)), companion(companion_sysid, 191) {
    hb.type = companion_type;  // MAV_TYPE_ONBOARD_CONTROLLER
    hb.autopilot = 8;          // MAV_AUTOPILOT_INVALID
  }
  static CopterConfig config(Action action) {
    CopterConfig c = Gcs::make_config();
    c.companion_failsafe.action = action;
    return c;
  }
  void beat() {
    mavlink::FrameBuffer fb;
    companion.send(hb, fb);
    g.copter.receive(g.ch, fb.bytes());
  }
  /// `seconds` of flight with the companion beating at 1 Hz.
  void fly_alive(int seconds) {
    for (int i = 0; i < seconds; ++i) {
      beat();
      g.run(1.0);
    }
  }
  /// Guided take-off to 10 m, then 20 m north, the companion alive throughout.
  void take_off_and_leave_home() {
    beat();
    ASSERT_EQ(g.set_mode(4), 0);
    ASSERT_EQ(g.arm(), 0);
    ASSERT_EQ(g.takeoff(10.0f), 0);
    fly_alive(12);
    g.go_to_relative(20, 0, 10);
    fly_alive(10);
    ASSERT_NEAR(g.pos().x(), 20.0, 1.0);
    ASSERT_GT(g.rel_alt(), 9.0);
  }
  bool has_event(const std::string& kind, const std::string& detail) {
    for (const auto& e : g.copter.events())
      if (e.kind == kind && e.detail == detail) return true;
    return false;
  }
  Gcs g;
  mavlink::Sender companion;
  mavlink::Heartbeat hb;
};

/// From silence to `mode`: the timeout is 5 s after the last HEARTBEAT, sent 1 s before the silence began; then
/// the vehicle comes down and disarms within `max_s`.
void expect_failsafe_into(CompanionRig& r, const std::string& mode, double max_s) {
  const double t = r.g.run_until([&] { return r.g.copter.truth().mode_name == mode; }, 10.0);
  ASSERT_GT(t, 3.9);
  EXPECT_LT(t, 4.1);
  EXPECT_TRUE(r.g.has_text("Companion Failsafe"));
  EXPECT_TRUE(r.has_event("FAILSAFE", "COMPANION"));
  r.g.run(0.1);
  EXPECT_EQ(r.g.heartbeat->system_status, kHeartbeatStatusCritical);
  ASSERT_GT(r.g.run_until([&] { return !r.g.copter.truth().armed; }, max_s), 0.0) << "still armed after " << max_s << " s";
  EXPECT_NEAR(r.g.pos().z(), 0.0, 0.2);
}

TEST(CompanionFailsafe, HeartbeatLossLandsWhereTheVehicleIs) {
  CompanionRig r(Action::Land);
  r.take_off_and_leave_home();
  expect_failsafe_into(r, "LAND", 60.0);
  EXPECT_NEAR(r.g.pos().x(), 20.0, 1.5);  // landed in place, not at home
}

TEST(CompanionFailsafe, HeartbeatLossReturnsHomeWithRtl) {
  CompanionRig r(Action::Rtl);
  r.take_off_and_leave_home();
  expect_failsafe_into(r, "RTL", 120.0);
  EXPECT_LT(r.g.pos().head<2>().norm(), 2.0) << "RTL lands at home";
}

TEST(CompanionFailsafe, OffKeepsFlying) {
  CompanionRig r(Action::Off);
  r.take_off_and_leave_home();
  r.g.run(15.0);
  EXPECT_EQ(r.g.copter.truth().mode_name, "GUIDED");
  EXPECT_FALSE(r.g.has_text("Companion Failsafe"));
}

TEST(CompanionFailsafe, NothingUntilACompanionWasSeen) {
  // as ArduCopter's GCS check: a vehicle that never heard its companion (none fitted) is not in failsafe
  CompanionRig r(Action::Land);
  ASSERT_EQ(r.g.set_mode(4), 0);
  ASSERT_EQ(r.g.arm(), 0);
  ASSERT_EQ(r.g.takeoff(10.0f), 0);
  r.g.run(20.0);
  EXPECT_EQ(r.g.copter.truth().mode_name, "GUIDED");
  EXPECT_FALSE(r.has_event("FAILSAFE", "COMPANION"));
}

TEST(CompanionFailsafe, OnlyTheVehiclesOwnOnboardComputerCounts) {
  for (const auto& [sysid, type] : {std::pair<uint8_t, uint8_t>{2, 18}, {1, 6}}) {  // another system; a GCS type
    CompanionRig r(Action::Land, sysid, type);
    r.take_off_and_leave_home();
    r.g.run(10.0);
    EXPECT_EQ(r.g.copter.truth().mode_name, "GUIDED") << "sysid " << int(sysid) << " type " << int(type);
  }
}

TEST(CompanionFailsafe, ClearsWhenHeartbeatsReturn) {
  CompanionRig r(Action::Land);
  r.take_off_and_leave_home();
  ASSERT_GT(r.g.run_until([&] { return r.g.copter.truth().mode_name == "LAND"; }, 10.0), 0.0);
  r.fly_alive(2);
  EXPECT_TRUE(r.g.has_text("Companion Failsafe Cleared"));
  EXPECT_EQ(r.g.heartbeat->system_status, kHeartbeatStatusActive);
  EXPECT_EQ(r.g.copter.truth().mode_name, "LAND") << "like ArduCopter, recovery does not undo the action";
}

TEST(CompanionFailsafe, ArmedOnTheGroundDisarms) {
  CompanionRig r(Action::Land);
  r.beat();
  ASSERT_EQ(r.g.set_mode(4), 0);
  ASSERT_EQ(r.g.arm(), 0);
  ASSERT_TRUE(r.g.copter.truth().armed);
  const double t = r.g.run_until([&] { return !r.g.copter.truth().armed; }, 8.0);
  ASSERT_GT(t, 4.8);  // the failsafe, not the auto-disarm (DISARM_DELAY 10 s)
  EXPECT_LT(t, 5.2);
  EXPECT_TRUE(r.has_event("FAILSAFE", "COMPANION"));
}

}  // namespace
}  // namespace skyweave::autopilot
