// A QGroundControl plan file uploaded by the agent's MCU over the mission protocol and flown in AUTO.
#include <gtest/gtest.h>

#include <set>

#include "run_helpers.hpp"

namespace skyweave::testing {
namespace {

void expect_square_flown(const std::string& dir) {
  const auto run = analysis::load_run(dir);
  std::set<std::string> reached;
  for (const auto& e : run.events)
    if (e.mav == 1 && e.event == "item_reached") reached.insert(e.detail.substr(0, e.detail.find(' ', 4)));
  // items 1..6 after home: takeoff, four corners, land
  for (int seq = 1; seq <= 5; ++seq) EXPECT_TRUE(reached.count("seq " + std::to_string(seq))) << "seq " << seq;
  const double arm = first_event(run, 1, "ARM"), disarm = first_event(run, 1, "DISARM");
  ASSERT_GT(arm, 0.0);
  EXPECT_GT(disarm, arm + 30.0);  // 160 m of square legs at <= 10 m/s plus climb and landing
  bool completed = false;
  for (const auto& e : run.events)
    if (e.mav == 1 && e.event == "MISSION_END") completed = e.detail == "completed";
  EXPECT_TRUE(completed);
}

TEST(FlyMission, QgcPlanFileIsUploadedAndFlownInAuto) {
  expect_square_flown(run_scenario("scenarios/fly-mission.yaml", "fly-plan"));
}

TEST(FlyMission, WaypointsFileFliesTheSameSquare) {
  expect_square_flown(
      run_scenario("scenarios/fly-mission.yaml", "fly-wpl", {{"vehicles.0.params.file", "missions/square.waypoints"}}));
}

}  // namespace
}  // namespace skyweave::testing
