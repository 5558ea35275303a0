// A unit test of the `square` mission with skyweave::testing: the same source file the plug-in is built from,
// registered through the entry point SKYWEAVE_MISSION_PLUGIN defines, flown on the engine in simulated time.
#include <gtest/gtest.h>

#include "skyweave/agent/agent.hpp"
#include "skyweave/testing/mission_test.hpp"
#include "skyweave/version.hpp"

// defined by SKYWEAVE_MISSION_PLUGIN in square_mission.cpp (include/skyweave/agent/plugin.hpp)
extern "C" int skyweave_register_missions_v1(skyweave::agent::MissionRegistry* registry, const char* skyweave_version);

namespace {

void register_square(skyweave::agent::MissionRegistry& registry) {
  skyweave_register_missions_v1(&registry, skyweave::kVersion);
}

TEST(SquareMission, FliesFourCornersAndLandsWhereItStarted) {
  skyweave::testing::MissionRun run;
  run.add_missions(register_square);
  run.vehicle(1).mission("square").param("side_m", "8");
  const auto result = run.fly(std::chrono::seconds(300));
  EXPECT_EQ(result.outcome(1), "completed");
  EXPECT_TRUE(result.has_event(1, "square_done"));
  EXPECT_TRUE(result.has_event(1, "LAND"));
  int corners = 0;
  for (const auto& e : result.events(1)) corners += e.event == "corner_reached";
  EXPECT_EQ(corners, 4);
  EXPECT_FALSE(result.final_state(1).armed);
  EXPECT_NEAR(result.final_state(1).north_m, 0.0, 1.0);  // the last corner is the start
  EXPECT_NEAR(result.final_state(1).east_m, 0.0, 1.0);
}

}  // namespace
