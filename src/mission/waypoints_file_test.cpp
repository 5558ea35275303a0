#include <gtest/gtest.h>

#include <cmath>

#include "skyweave/mission/mission_files.hpp"
#include "test_support.hpp"

namespace skyweave::mission {
namespace {

using mavlink::to_wire;
using mavlink::MavCmd;
using mavlink::MavFrame;

using test::expect_config_error;

// As Mission Planner / MAVProxy write it (tabs, many digits, CRLF line ends).
const char* kSample =
    "QGC WPL 110\r\n"
    "0\t1\t0\t16\t0\t0\t0\t0\t-35.363261\t149.165230\t584.090000\t1\r\n"
    "1\t0\t3\t22\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t-35.36326100\t149.16523000\t20.000000\t1\r\n"
    "2\t0\t3\t178\t1.00000000\t5.00000000\t-1.00000000\t0.00000000\t0.00000000\t0.00000000\t0.000000\t1\r\n"
    "3\t0\t3\t16\t3.00000000\t0.00000000\t0.00000000\tnan\t-35.36236140\t149.16523110\t30.000000\t1\r\n"
    "4\t0\t3\t21\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t0.000000\t1\r\n";

TEST(Waypoints, ReadsMissionPlannerSample) {
  const MissionPlan plan = parse_waypoints(kSample, "sample.waypoints");
  ASSERT_EQ(plan.items.size(), 5u);
  const MissionItem& home = plan.items[0];
  EXPECT_EQ(home.current, 1);
  EXPECT_EQ(home.frame, to_wire(MavFrame::Global));
  EXPECT_EQ(home.x, -353632610);
  EXPECT_EQ(home.y, 1491652300);
  EXPECT_FLOAT_EQ(home.z, 584.09f);
  EXPECT_EQ(plan.items[1].command, to_wire(MavCmd::NavTakeoff));
  EXPECT_FLOAT_EQ(plan.items[1].z, 20.0f);
  EXPECT_EQ(plan.items[2].command, to_wire(MavCmd::DoChangeSpeed));
  EXPECT_FLOAT_EQ(plan.items[2].param2, 5.0f);
  EXPECT_FLOAT_EQ(plan.items[2].param3, -1.0f);
  EXPECT_FLOAT_EQ(plan.items[3].param1, 3.0f);
  EXPECT_TRUE(std::isnan(plan.items[3].param4));
  EXPECT_EQ(plan.items[3].x, -353623614);
  EXPECT_EQ(plan.items[4].command, to_wire(MavCmd::NavLand));
  for (size_t i = 0; i < plan.items.size(); ++i) EXPECT_EQ(plan.items[i].seq, i);
  EXPECT_TRUE(plan.fence.empty());
}

TEST(Waypoints, RoundTrips) {
  MissionPlan plan;
  plan.items.push_back(make_home_item(43.000755, -78.776023, 180.0));
  plan.items.push_back(make_item(to_wire(MavCmd::NavTakeoff), to_wire(MavFrame::GlobalRelativeAlt), 43.000755, -78.776023, 10.0, {0, 0, 0, NAN}));
  plan.items.push_back(make_item(to_wire(MavCmd::NavWaypoint), to_wire(MavFrame::GlobalRelativeAlt), -89.9999999, -179.9999999, 0.1f,
                                 {1.5f, 0.25f, 0, 359.5f}));
  plan.items.push_back(make_item(to_wire(MavCmd::NavWaypoint), 1 /* LOCAL_NED */, 12.3456, -7.5, -3.0));
  plan.items.push_back(make_item(to_wire(MavCmd::DoJump), to_wire(MavFrame::Mission), 0, 0, 0, {2, 3, 0, 0}));
  MissionItem unset = make_item(to_wire(MavCmd::NavLand), to_wire(MavFrame::GlobalRelativeAlt), NAN, NAN, 0.0);
  unset.autocontinue = 0;
  plan.items.push_back(unset);
  renumber(plan.items);
  const std::string text = format_waypoints(plan);
  EXPECT_EQ(text.substr(0, 12), "QGC WPL 110\n");
  EXPECT_NE(text.find("0\t1\t0\t16\t0\t0\t0\t0\t43.000755\t-78.776023\t180\t1\n"), std::string::npos) << text;
  EXPECT_EQ(parse_waypoints(text, "rt.waypoints"), plan);
}

TEST(Waypoints, PlanSampleItemsSurviveBothFormats) {
  const std::string path = test::source_path("src/mission/testdata/qgc_sample.plan");
  const MissionPlan plan = read_mission_file(path);
  const MissionPlan wpl = parse_waypoints(format_waypoints(plan), "from-plan.waypoints");
  EXPECT_EQ(wpl.items, plan.items);
}

TEST(Waypoints, AcceptsSpacesAndBlankLines) {
  const MissionPlan plan = parse_waypoints(
      "QGC WPL 110\n0 1 0 16 0 0 0 0 1.5 2.5 10 1\n\n1  0  3  16  0 0 0 0   1.6 2.6 20 1\n\n", "spaces.waypoints");
  ASSERT_EQ(plan.items.size(), 2u);
  EXPECT_EQ(plan.items[1].x, 16000000);
}

TEST(Waypoints, MalformedFilesGiveClearErrors) {
  expect_config_error([] { parse_waypoints("", "e.waypoints"); }, {"e.waypoints:1:", "empty file"});
  expect_config_error([] { parse_waypoints("QGC WPL 110\n", "e.waypoints"); }, {"e.waypoints:1:", "home", "missing"});
  expect_config_error([] { parse_waypoints("hello\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\t3\t1\n", "h.waypoints"); },
                      {"h.waypoints:1:", "not a QGC WPL file"});
  expect_config_error([] { parse_waypoints("QGC WPL 120\n", "v.waypoints"); },
                      {"v.waypoints:1:", "unsupported header 'QGC WPL 120'"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\t3\t1\n1\t0\t3\t16\t0\t0\t0\t1\t2\t3\t1\n", "c.waypoints"); },
      {"c.waypoints:3:", "expected 12 tab-separated fields", "found 11"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\tx1\t0\t0\t1\t2\t3\t1\n", "n.waypoints"); },
      {"n.waypoints:2:", "field 'param2' (column 6)", "expected a number, got 'x1'"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\t3\t1\n2\t0\t3\t16\t0\t0\t0\t0\t1\t2\t3\t1\n", "s.waypoints"); },
      {"s.waypoints:3:", "seq 2 out of order (expected 1)"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t91\t2\t3\t1\n", "l.waypoints"); },
      {"l.waypoints:2:", "field 'latitude/x'", "a latitude in [-90, 90]"});
  // fuzz finding: a home line in a local frame (4) with longitude 478.77 read, then its .plan did not
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t4\t16\t0\t0\t0\t0\t43.000755\t478.7723\t0\t1\n", "h.waypoints"); },
      {"h.waypoints:2:", "field 'longitude/y'", "a longitude in [-180, 180] (line 0 is the home position)"});
  // fuzz finding: a home line whose longitude was "nan" (MISSION_ITEM_INT's unset y) read, then its .plan did not
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t0\t0\t0\t0\t43.000\t478.770\t0\t0\tnan\t43.000723\t1\n", "u.waypoints"); },
      {"u.waypoints:2:", "field 'longitude/y'", "got 'nan'", "(line 0 is the home position)"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\tnan\t2\t3\t1\n", "u.waypoints"); },
      {"u.waypoints:2:", "field 'latitude/x'", "got 'nan'"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\tnan\t1\n", "u.waypoints"); },
      {"u.waypoints:2:", "field 'altitude/z'", "got 'nan'"});
  // ... while a waypoint's unset latitude/longitude stays allowed
  EXPECT_TRUE(std::isnan(
      parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\t3\t1\n1\t0\t3\t16\t0\t0\t0\t0\tnan\tnan\t3\t1\n", "w")
          .items[1]
          .param5()));
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\t1e39\t1\n", "z.waypoints"); },
      {"z.waypoints:2:", "field 'altitude/z'", "fits a 32-bit float", "got '1e39'"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16\tinf\t0\t0\t0\t1\t2\t3\t1\n", "i.waypoints"); },
      {"i.waypoints:2:", "field 'param1'", "fits a 32-bit float"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t70000\t0\t0\t0\t0\t1\t2\t3\t1\n", "cmd.waypoints"); },
      {"cmd.waypoints:2:", "field 'command' (column 4)", "[0, 65535]"});
  expect_config_error(
      [] { parse_waypoints("QGC WPL 110\n0\t1\t0\t16.0\t0\t0\t0\t0\t1\t2\t3\t1\n", "f.waypoints"); },
      {"field 'command'", "got '16.0'"});
}

}  // namespace
}  // namespace skyweave::mission
