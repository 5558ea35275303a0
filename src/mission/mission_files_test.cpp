#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "skyweave/mission/mission_files.hpp"
#include "test_support.hpp"

namespace skyweave::mission {
namespace {

using mavlink::to_wire;
using mavlink::MavCmd;
using mavlink::MavFrame;

using test::expect_config_error;

MissionPlan small_plan() {
  MissionPlan plan;
  plan.items.push_back(make_home_item(43.000755, -78.776023, 180.0));
  plan.items.push_back(make_item(to_wire(MavCmd::NavTakeoff), to_wire(MavFrame::GlobalRelativeAlt), 43.000755, -78.776023, 10.0, {0, 0, 0, NAN}));
  plan.items.push_back(make_item(to_wire(MavCmd::NavLand), to_wire(MavFrame::GlobalRelativeAlt), 43.000755, -78.776023, 0.0, {0, 0, 0, NAN}));
  renumber(plan.items);
  return plan;
}

TEST(MissionFiles, DetectsFormatFromContent) {
  const MissionPlan plan = small_plan();
  EXPECT_EQ(parse_mission_text("\n  " + format_qgc_plan(plan), "a"), plan);
  EXPECT_EQ(parse_mission_text("\xEF\xBB\xBF" + format_waypoints(plan), "b"), plan);
  expect_config_error([] { parse_mission_text("name: not a mission\n", "x.yaml"); },
                      {"x.yaml:1:", "not a mission file"});
}

TEST(MissionFiles, WriteAndReadBothExtensions) {
  const MissionPlan plan = small_plan();
  for (const char* ext : {".plan", ".waypoints"}) {
    const std::string path = ::testing::TempDir() + "skyweave_mission_files_test" + ext;
    write_mission_file(plan, path);
    EXPECT_EQ(read_mission_file(path), plan) << ext;
    std::remove(path.c_str());
  }
  expect_config_error([&] { write_mission_file(plan, ::testing::TempDir() + "m.kml"); },
                      {"m.kml", "unknown mission file extension"});
  expect_config_error([] { read_mission_file("/nonexistent/dir/none.plan"); },
                      {"/nonexistent/dir/none.plan", "cannot open mission file"});
}

// scenarios/missions/square.{plan,waypoints}: take off to 10 m, a 40 m square, land; both files the same mission.
TEST(MissionFiles, ShippedSquareMissionsAgree) {
  const MissionPlan plan = read_mission_file(test::source_path("scenarios/missions/square.plan"));
  const MissionPlan wpl = read_mission_file(test::source_path("scenarios/missions/square.waypoints"));
  EXPECT_EQ(plan.items, wpl.items);
  ASSERT_EQ(plan.items.size(), 7u);
  EXPECT_EQ(plan.items[1].command, to_wire(MavCmd::NavTakeoff));
  EXPECT_FLOAT_EQ(plan.items[1].z, 10.0f);
  EXPECT_EQ(plan.items[6].command, to_wire(MavCmd::NavLand));
  // corners 2..5, each leg about 40 m (WGS84 radii of curvature: plenty at this size)
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  const double a_m = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double s2 = std::pow(std::sin(plan.items[2].param5() * kDegToRad), 2.0);
  const double meridian_m = a_m * (1.0 - e2) / std::pow(1.0 - e2 * s2, 1.5);
  const double normal_m = a_m / std::sqrt(1.0 - e2 * s2);
  for (size_t i = 2; i <= 5; ++i) {
    const MissionItem& a = plan.items[i];
    const MissionItem& b = plan.items[i == 5 ? 2 : i + 1];
    EXPECT_EQ(a.command, to_wire(MavCmd::NavWaypoint));
    EXPECT_FLOAT_EQ(a.z, 10.0f);
    const double dn = (b.param5() - a.param5()) * kDegToRad * meridian_m;
    const double de = (b.param6() - a.param6()) * kDegToRad * normal_m * std::cos(a.param5() * kDegToRad);
    EXPECT_NEAR(std::hypot(dn, de), 40.0, 0.2) << "leg from seq " << i;
  }
}

}  // namespace
}  // namespace skyweave::mission
