// Flight events derived from HEARTBEAT / EXTENDED_SYS_STATE reports, named and ordered as the emulator's.
#include "skyweave/companion/flight_events.hpp"

#include <gtest/gtest.h>

#include "skyweave/mavlink/copter_mode.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::companion {
namespace {

constexpr uint32_t kStabilize = static_cast<uint32_t>(mavlink::CopterMode::Stabilize);
constexpr uint32_t kGuided = static_cast<uint32_t>(mavlink::CopterMode::Guided);
constexpr uint32_t kLand = static_cast<uint32_t>(mavlink::CopterMode::Land);
constexpr uint8_t kOnGround = mavlink::to_wire(mavlink::MavLandedState::OnGround);
constexpr uint8_t kInAir = mavlink::to_wire(mavlink::MavLandedState::InAir);
constexpr uint8_t kLanding = mavlink::to_wire(mavlink::MavLandedState::Landing);

agent::VehicleState state(bool armed, uint32_t mode, uint8_t landed, bool connected = true) {
  agent::VehicleState s;
  s.connected = connected;
  s.armed = armed;
  s.custom_mode = mode;
  s.landed_state = landed;
  return s;
}

std::vector<FlightEvent> feed(FlightEventTracker& t, const std::vector<agent::VehicleState>& reports) {
  std::vector<FlightEvent> all;
  for (const auto& r : reports)
    for (const auto& e : t.update(r)) all.push_back(e);
  return all;
}

TEST(FlightEvents, AFlightGivesTheEmulatorsEventsInItsOrder) {
  FlightEventTracker t;
  const auto all = feed(t, {state(false, kStabilize, kOnGround), state(false, kGuided, kOnGround),
                            state(true, kGuided, kOnGround), state(true, kGuided, kInAir), state(true, kLand, kLanding),
                            state(true, kLand, kOnGround), state(false, kLand, kOnGround)});
  const std::vector<FlightEvent> expected{{"MODE", "GUIDED"}, {"ARM", "GUIDED"}, {"TAKEOFF", "GUIDED"},
                                          {"MODE", "LAND"},   {"LAND", "LAND"},  {"DISARM", ""}};
  EXPECT_EQ(all, expected);
  EXPECT_FALSE(t.airborne());
}

TEST(FlightEvents, SeveralChangesInOneReportKeepTheFlightOrder) {
  FlightEventTracker t;
  const auto e = feed(t, {state(false, kStabilize, kOnGround), state(true, kGuided, kInAir)});
  const std::vector<FlightEvent> expected{{"MODE", "GUIDED"}, {"ARM", "GUIDED"}, {"TAKEOFF", "GUIDED"}};
  EXPECT_EQ(e, expected);
  EXPECT_TRUE(t.airborne());
}

TEST(FlightEvents, ADisarmWhileReportedAirborneIsALanding) {
  // EXTENDED_SYS_STATE still says LANDING when the HEARTBEAT says disarmed; the late ON_GROUND adds nothing
  FlightEventTracker t;
  const auto e = feed(t, {state(true, kLand, kLanding), state(false, kLand, kLanding), state(false, kLand, kOnGround),
                          state(false, kLand, kInAir)});
  EXPECT_EQ(e, (std::vector<FlightEvent>{{"LAND", "LAND"}, {"DISARM", ""}}));
}

TEST(FlightEvents, TheFirstReportAndALinkGoingQuietAreNoEvents) {
  FlightEventTracker t;
  // an agent started beside a vehicle already flying learns its state: nothing happened
  EXPECT_TRUE(t.update(state(true, kGuided, kInAir)).empty());
  EXPECT_TRUE(t.airborne());
  EXPECT_TRUE(t.update(state(true, kGuided, kInAir, false)).empty());
  // what changed while the link was down shows when it is back
  EXPECT_EQ(t.update(state(true, kLand, kInAir)), (std::vector<FlightEvent>{{"MODE", "LAND"}}));
}

TEST(FlightEvents, AnUndefinedLandedStateSaysNothingAboutTakeoff) {
  FlightEventTracker t;
  EXPECT_TRUE(feed(t, {state(true, kGuided, 0), state(true, kGuided, 0)}).empty());
  EXPECT_TRUE(airborne(state(true, kGuided, kLanding)));
  EXPECT_FALSE(airborne(state(true, kGuided, 0)));
}

}  // namespace
}  // namespace skyweave::companion
