// The coverage mission against the real built-in flight controller (testing::MissionRun): the plan is uploaded
// with the mission protocol (DO_CHANGE_SPEED after the take-off), flown in AUTO at the target speed, every cell
// is reached and reported; bad parameters are refused before the flight, naming the parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "skyweave/testing/mission_test.hpp"

namespace skyweave::agent {
namespace {

std::string source_dir() {
  const char* d = std::getenv("SKYWEAVE_SOURCE_DIR");
  return d ? d : ".";
}
std::string small_area() { return source_dir() + "/tests/integration/data/coverage-3x4.yaml"; }

nlohmann::json results_of(const testing::RunResult& r, MavId id) {
  std::ifstream in(r.out_dir() + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  for (const auto& m : summary["mavs"])
    if (m["id"] == id) return m.value("results", nlohmann::json::object());
  return nlohmann::json::object();
}

// The fastest ground speed in telemetry.csv of MAV `id`.
double max_ground_speed_m_s(const testing::RunResult& r, MavId id) {
  std::ifstream in(r.out_dir() + "/telemetry.csv");
  std::string line;
  std::getline(in, line);
  double fastest = 0.0;
  while (std::getline(in, line)) {
    double t = 0, lat = 0, lon = 0, alt = 0, rel = 0, vn = 0, ve = 0;
    unsigned mav = 0;
    if (std::sscanf(line.c_str(), "%lf,%u,%lf,%lf,%lf,%lf,%lf,%lf", &t, &mav, &lat, &lon, &alt, &rel, &vn, &ve) == 8 &&
        mav == id)
      fastest = std::max(fastest, std::hypot(vn, ve));
  }
  return fastest;
}

TEST(Coverage, PlansUploadsAndFliesEveryCellAtTheTargetSpeed) {
  testing::MissionRun run;
  run.vehicle(1).mission("coverage").param("area", small_area()).param("algorithm", "lkhd").param("speed_m_s", "4");
  const testing::RunResult r = run.fly(std::chrono::seconds(400));
  EXPECT_EQ(r.outcome(1), "completed");
  const nlohmann::json res = results_of(r, 1);
  EXPECT_EQ(res["algorithm"], "lkhd");
  EXPECT_EQ(res["cells"], 11.0);
  EXPECT_EQ(res["cells_reached"], 11.0);
  EXPECT_EQ(res["coverage"], 1.0);
  int covered = 0;
  for (const auto& e : r.events(1)) covered += e.event == "cell_covered";
  EXPECT_EQ(covered, 11);
  EXPECT_TRUE(r.has_event(1, "plan_uploaded"));
  EXPECT_FALSE(r.final_state(1).armed);
  // DO_CHANGE_SPEED 4 m/s holds the legs below WPNAV_SPEED's 10 m/s
  const double fastest = max_ground_speed_m_s(r, 1);
  EXPECT_GT(fastest, 3.0);
  EXPECT_LT(fastest, 4.5);
}

TEST(Coverage, FliesAWaypointsFileAndCountsItsWaypoints) {
  testing::MissionRun run;
  run.vehicle(1).mission("coverage").param("file", source_dir() + "/scenarios/missions/square.waypoints");
  const testing::RunResult r = run.fly(std::chrono::seconds(400));
  EXPECT_EQ(r.outcome(1), "completed");
  const nlohmann::json res = results_of(r, 1);
  EXPECT_EQ(res["algorithm"], "file");
  EXPECT_GT(res["cells"].get<double>(), 2.0);
  EXPECT_EQ(res["cells_reached"], res["cells"]);
  EXPECT_FALSE(res.contains("planned_energy"));
}

void expect_refused(const std::vector<std::pair<std::string, std::string>>& params, const std::string& field) {
  testing::MissionRun run;
  auto& v = run.vehicle(1).mission("coverage");
  for (const auto& [k, value] : params) v.param(k, value);
  try {
    run.fly(std::chrono::seconds(10));
    ADD_FAILURE() << "accepted; expected an error naming " << field;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + field + "'"), std::string::npos) << e.what();
  }
}

TEST(Coverage, BadParametersAreRefusedNamingTheField) {
  expect_refused({}, "area");                                                       // neither area nor file
  expect_refused({{"area", small_area()}, {"file", "x.waypoints"}}, "file");         // both
  expect_refused({{"area", "/nonexistent/area.yaml"}}, "area");                      // unreadable
  expect_refused({{"area", small_area()}, {"start", "9,9"}}, "start");               // outside the grid
  expect_refused({{"area", small_area()}, {"start", "0;3"}}, "start");               // not ROW,COL
  expect_refused({{"area", small_area()}, {"start", "1,1"}}, "area");                // on the obstacle
  expect_refused({{"area", small_area()}, {"drones", "2"}, {"drone", "3"}}, "drone");  // no such share
  expect_refused({{"area", small_area()}, {"algorithm", "astar"}}, "algorithm");
}

}  // namespace
}  // namespace skyweave::agent
