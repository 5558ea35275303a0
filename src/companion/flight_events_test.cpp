// Flight events derived from HEARTBEAT / EXTENDED_SYS_STATE reports, named and ordered as the emulator's.
#include "skyweave/companion/flight_events.hpp"

#include <gtest/gtest.h>

namespace skyweave::companion {
namespace {

constexpr uint32_t kStabilize = 0, kGuided = 4, kLand = 9;
constexpr uint8_t kOnGround = 1, kInAir = 2, kLanding = 4;

agent::VehicleState state(bool armed, uint32_t mode, uint8_t landed, bool connected = true) {
  agent::VehicleState s;
  s.connected = connected;
  s.armed = armed;
  s.custom_mode = mode;
  s.landed_state = landed;
  return s;
}

TEST(FlightEvents, AFlightGivesTheEmulatorsEventsInItsOrder) {
  std::vector<agent::VehicleState> reports{state(false, kStabilize, kOnGround), state(false, kGuided, kOnGround),
                                           state(true, kGuided, kOnGround),     state(true, kGuided, kInAir),
                                           state(true, kLand, kLanding),        state(true, kLand, kOnGround),
                                           state(false, kLand, kOnGround)};
  std::vector<FlightEvent> all;
  for (size_t i = 1; i < reports.size(); ++i)
    for (const auto& e : flight_events(reports[i - 1], reports[i], false)) all.push_back(e);
  const std::vector<FlightEvent> expected{{"MODE", "GUIDED"}, {"ARM", "GUIDED"}, {"TAKEOFF", "GUIDED"},
                                          {"MODE", "LAND"},   {"LAND", "LAND"},  {"DISARM", ""}};
  EXPECT_EQ(all, expected);
}

TEST(FlightEvents, SeveralChangesInOneReportKeepTheFlightOrder) {
  const auto e = flight_events(state(false, kStabilize, kOnGround), state(true, kGuided, kInAir), false);
  const std::vector<FlightEvent> expected{{"MODE", "GUIDED"}, {"ARM", "GUIDED"}, {"TAKEOFF", "GUIDED"}};
  EXPECT_EQ(e, expected);
}

TEST(FlightEvents, TheFirstReportAndALinkGoingQuietAreNoEvents) {
  // an agent started beside a vehicle already flying learns its state: nothing happened
  EXPECT_TRUE(flight_events(agent::VehicleState{}, state(true, kGuided, kInAir), true).empty());
  EXPECT_TRUE(flight_events(state(true, kGuided, kInAir), state(true, kGuided, kInAir, false), false).empty());
  // what changed while the link was down shows when it is back
  const auto back = flight_events(state(true, kGuided, kInAir, false), state(true, kLand, kInAir), false);
  EXPECT_EQ(back, (std::vector<FlightEvent>{{"MODE", "LAND"}}));
}

TEST(FlightEvents, AnUndefinedLandedStateSaysNothingAboutTakeoff) {
  EXPECT_TRUE(flight_events(state(true, kGuided, 0), state(true, kGuided, kInAir), false).empty());
  EXPECT_TRUE(airborne(state(true, kGuided, kLanding)));
  EXPECT_FALSE(airborne(state(true, kGuided, 0)));
}

}  // namespace
}  // namespace skyweave::companion
